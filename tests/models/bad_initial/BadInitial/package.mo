package BadInitial "A steady-state initial equation on a state that is also fixed: over-determined"
  model Broken
    input Real u;
    Real x(start = 0, fixed = true);
  initial equation
    der(x) = 0;
  equation
    der(x) = u - x;
  end Broken;
end BadInitial;
