within Conformance;
model ImplicitInitial "An implicit, nonlinear initial equation x^3 + x = 10 (Newton): x(0) = 2, x = 2*exp(-t)"
  Real x(start = 1) "State, its start value only Newton's first guess";
initial equation
  x^3 + x = 10;
equation
  der(x) = -x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end ImplicitInitial;
