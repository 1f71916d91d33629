package BadInitial "A steady-state initial equation, which needs an initialization system"
  model Broken
    input Real u;
    Real x;
  initial equation
    der(x) = 0;
  equation
    der(x) = u - x;
  end Broken;
end BadInitial;
