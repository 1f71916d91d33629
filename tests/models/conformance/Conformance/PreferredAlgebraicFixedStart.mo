within Conformance;
model PreferredAlgebraicFixedStart "As AlgebraicFixedStart, with stateSelect=prefer on y: y = 2*exp(-t)"
  Real x "State";
  Real y(start = 2, fixed = true, stateSelect = StateSelect.prefer) "Algebraic variable, preferred as state";
equation
  der(x) = -x;
  y = 2*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end PreferredAlgebraicFixedStart;
