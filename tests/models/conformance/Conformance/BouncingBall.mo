within Conformance;
model BouncingBall "A ball dropped from h0, bouncing with restitution e: a when-equation on a state event with reinit"
  parameter Real g(unit="m/s2") = 9.81 "Gravity";
  parameter Real e = 0.8 "Coefficient of restitution";
  parameter Real h0(unit="m") = 1 "Drop height";
  Real h(unit="m", start = h0, fixed = true) "Height";
  Real v(unit="m/s", start = 0, fixed = true) "Velocity";
  discrete Real t_bounce(unit="s", start = 0, fixed = true) "Time of the last bounce";
  discrete Integer n(start = 0, fixed = true) "Number of bounces";
equation
  der(h) = v;
  der(v) = -g;
  when h < 0 then
    reinit(v, -e*pre(v));
    t_bounce = time;
    n = pre(n) + 1;
  end when;
  annotation(experiment(StartTime=0, StopTime=2, Tolerance=1e-8, Interval=0.001));
end BouncingBall;
