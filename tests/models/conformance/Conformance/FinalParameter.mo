within Conformance;
model FinalParameter "A final parameter is not tunable: x = exp(-k*t) with k = 3"
  final parameter Real k(unit="1/s") = 3 "Rate, final";
  Real x(start = 1, fixed = true) "State";
equation
  der(x) = -k*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end FinalParameter;
