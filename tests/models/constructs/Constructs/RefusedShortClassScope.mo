within Constructs;
model RefusedShortClassScope "A short class's modifier is looked up where it is defined: rumoca 0.10.2 looks in the base (y would be 2, not 1)"
  constant Real x = 1.0;
  model A
    constant Real x = 2.0;
    Real y = 3.0;
  end A;
  model B = A(y = x);
  B b;
end RefusedShortClassScope;
