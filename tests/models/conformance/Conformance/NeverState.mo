within Conformance;
model NeverState "stateSelect=never on the only candidate state"
  Real x(start = 1, fixed = true, stateSelect = StateSelect.never) "Differentiated variable";
equation
  der(x) = -x;
end NeverState;
