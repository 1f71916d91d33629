package BadSingularLoop "A balanced model whose algebraic loop does not determine its unknowns"
  model Broken
    input Real u;
    output Real y;
    Real z;
  equation
    y + z = u;
    2*y + 2*z = 2*u;
  end Broken;
end BadSingularLoop;
