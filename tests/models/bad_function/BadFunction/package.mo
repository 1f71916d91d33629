package BadFunction "A model calling a user-defined function, which the embedded back end refuses"
  function twice
    input Real v;
    output Real w;
  algorithm
    w := 2*v;
  end twice;
  model Broken
    Real x(start=1, fixed=true);
  equation
    der(x) = -twice(x);
  end Broken;
end BadFunction;
