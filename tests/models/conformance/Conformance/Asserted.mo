within Conformance;
model Asserted "An assert on a state: x = exp(-t) falls below the limit at t = ln(1/limit)"
  parameter Real limit = 0.5 "Smallest allowed value of x";
  Real x(start = 1, fixed = true) "State";
equation
  der(x) = -x;
  assert(x > limit, "x fell below the limit");
  annotation(experiment(StartTime=0, StopTime=0.5, Tolerance=1e-8, Interval=0.01));
end Asserted;
