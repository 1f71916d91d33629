within ClosureLib.Used;
model Model "x(t) = exp(-k t), y = x/2: uses a function and a constant of its package"
  Real x(start = 1, fixed = true) "Decaying state";
  Real y "Half of x";
equation
  der(x) = -k * x;
  y = halve(x);
  annotation(experiment(StopTime = 1));
end Model;
