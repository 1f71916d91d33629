within Conformance;
model OverdeterminedStart "A fixed start and an initial equation for the same state"
  Real x(start = 1, fixed = true) "State";
initial equation
  x = 2;
equation
  der(x) = -x;
end OverdeterminedStart;
