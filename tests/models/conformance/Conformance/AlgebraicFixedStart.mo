within Conformance;
model AlgebraicFixedStart "A fixed start on an algebraic variable: y(0) = 2, so x(0) = 1 and y = 2*exp(-t)"
  Real x "State";
  Real y(start = 2, fixed = true) "Algebraic variable with a fixed start";
equation
  der(x) = -x;
  y = 2*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end AlgebraicFixedStart;
