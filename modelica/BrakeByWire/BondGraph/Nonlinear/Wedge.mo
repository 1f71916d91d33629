within BrakeByWire.BondGraph.Nonlinear;
model Wedge "Self-reinforcing wedge (Eqs 9e-9g): travel-to-normal transformer plus the pad friction the disc supplies"
  extends BrakeByWire.Interfaces.TwoPort;
  parameter BrakeByWire.Units.Angle alpha "Wedge angle";
  parameter BrakeByWire.Units.DimensionlessRatio mu_cal(min=0) "Friction coefficient between pad and disc";
  BrakeByWire.Units.Velocity V_w "Wedge travel speed (flow into port_a)";
  BrakeByWire.Units.Force F_N "Normal (clamp) force on the pad (effort at port_b)";
  BrakeByWire.Units.Force F_B "Friction (braking) force between pad and disc, Eq 9g";
  BrakeByWire.Units.Power discPower "Power the rotating disc delivers into the wedge through pad friction";
equation
  assert(alpha > 0 and alpha < 1.5707963267948966, "Wedge: the angle alpha must lie in (0, pi/2) rad");
  V_w = port_a.f;
  F_N = port_b.e;
  // Normal speed of the pad: the wedge climbs its incline.
  -port_b.f = tan(alpha)*V_w;
  // Force along the travel: the normal reaction resolved on the incline, less the pad friction
  // that drags the wedge further in (the disc is taken to slide forward faster than the wedge).
  F_B = mu_cal*F_N;
  port_a.e = tan(alpha)*F_N - F_B;
  discPower = F_B*V_w;
  annotation (Documentation(info="<html>
<p>port_a is the wedge travel (flow V_w), port_b the pad's normal motion (flow V_w tan(alpha)).
Power balance: <code>port_a.e*V_w + discPower = F_N*V_w*tan(alpha)</code>, so the element is
energy-consistent once the disc's share <code>discPower</code> is counted as a source.
With the wedge inertia m_w (1 + tan(alpha)^2) on the travel junction and K_cal on port_b,
this gives Eq 9e: m_w (1 + tan^2 alpha) dV_w/dt = F_m / cos(alpha) + K_cal X_w tan(alpha) (mu_cal - tan(alpha)).</p></html>"),
    Icon(graphics={Polygon(points={{-60,-30},{60,-30},{60,30},{-60,-30}}, lineColor={0,0,0}, fillColor={220,220,220}, fillPattern=FillPattern.Solid),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="alpha=%alpha", lineColor={0,0,0})}));
end Wedge;
