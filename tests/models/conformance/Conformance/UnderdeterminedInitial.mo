within Conformance;
model UnderdeterminedInitial "A free parameter that no initial equation determines"
  parameter Real p(fixed = false) "Free parameter";
  Real x(start = 1, fixed = true) "State";
equation
  der(x) = -p*x;
end UnderdeterminedInitial;
