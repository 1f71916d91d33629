within Conformance;
model UnsolvableInitial "An initial equation without a real solution, x^2 + 1 = 0: Newton cannot converge"
  Real x(start = 1) "State";
initial equation
  x^2 + 1 = 0;
equation
  der(x) = -x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end UnsolvableInitial;
