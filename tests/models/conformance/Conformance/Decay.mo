within Conformance;
model Decay "First-order decay from a fixed start: x = x0*exp(-k*t)"
  parameter Real k(unit="1/s") = 2 "Rate";
  parameter Real x0 = 1.5 "Initial value";
  Real x(start = x0, fixed = true, nominal = 1e-3, stateSelect = StateSelect.prefer) "Decaying state";
equation
  der(x) = -k*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end Decay;
