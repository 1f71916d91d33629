package BadSyntax "A model with a syntax error (missing semicolon), for the error-message test"
  model Broken
    Real x(start=1, fixed=true);
  equation
    der(x) = -x
  end Broken;
end BadSyntax;
