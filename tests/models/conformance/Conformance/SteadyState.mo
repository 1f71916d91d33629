within Conformance;
model SteadyState "Steady-state initialization der(x) = 0: x(0) = u/k, x stays there"
  parameter Real k = 2 "Rate";
  parameter Real u = 3 "Constant excitation";
  Real x "State";
initial equation
  der(x) = 0;
equation
  der(x) = u - k*x;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end SteadyState;
