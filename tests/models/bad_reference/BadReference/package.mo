package BadReference "A model using a variable it never declares"
  model Broken
    Real x(start=1, fixed=true);
  equation
    der(x) = -q;
  end Broken;
end BadReference;
