within Conformance;
model MixedInitial "Steady state with a free parameter: der(x) = 0 and x + p = 3 give x = 1, p = 2"
  parameter Real k = 2 "Rate";
  parameter Real p(fixed = false) "Source, found by initialization";
  Real x "State";
initial equation
  der(x) = 0;
  x + p = 3;
equation
  der(x) = p - k*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end MixedInitial;
