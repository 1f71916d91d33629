within Conformance;
model InitialStateFromParameter "Initial equation state = f(parameters), state not fixed: x = 2*p*exp(-t)"
  parameter Real p = 0.75 "Half the initial value";
  Real x(fixed = false) "State set by the initial equation";
initial equation
  x = 2*p;
equation
  der(x) = -x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end InitialStateFromParameter;
