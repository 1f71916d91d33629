within Conformance;
model AlwaysState "stateSelect=always on a variable that is not differentiated"
  Real x(start = 1, fixed = true) "State";
  Real y(stateSelect = StateSelect.always) "Asked to be a state";
equation
  der(x) = -x;
  y = 2*x;
end AlwaysState;
