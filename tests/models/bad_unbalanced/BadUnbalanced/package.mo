package BadUnbalanced "A model with more unknowns than equations, for the error-message test"
  model Broken
    Real x(start=1, fixed=true);
    Real y "has no equation";
  equation
    der(x) = -x;
  end Broken;
end BadUnbalanced;
