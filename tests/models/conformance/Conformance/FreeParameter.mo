within Conformance;
model FreeParameter "A parameter computed at initialization: p = 2*x(0) = 2, x = exp(-p*t)"
  parameter Real p(fixed = false, start = 1) "Rate, found by initialization";
  Real x(start = 1, fixed = true) "State";
initial equation
  p = 2*x;
equation
  der(x) = -p*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end FreeParameter;
