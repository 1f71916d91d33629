within BrakeByWire.Vehicle;
model BurckhardtTyre "Longitudinal tyre force from slip, Burckhardt law (dissipative two-port)"
  extends BrakeByWire.Interfaces.TwoPort;
  parameter BrakeByWire.Units.Force F_z(min=0) "Normal load on the tyre";
  parameter BrakeByWire.Units.DimensionlessRatio c1 = 1.2801 "Burckhardt c1 (dry asphalt, first author's model)";
  parameter BrakeByWire.Units.DimensionlessRatio c2 = 23.99 "Burckhardt c2 (dry asphalt, first author's model)";
  parameter BrakeByWire.Units.DimensionlessRatio c3 = 0.52 "Burckhardt c3 (dry asphalt, first author's model)";
  parameter BrakeByWire.Units.Velocity v_min(min=0) = 0.1 "Speed below which the slip definition is regularized (numerical choice)";
  BrakeByWire.Units.Velocity v_rim "Speed of the tyre's rim, omega*R_eff (flow into port_a)";
  BrakeByWire.Units.Velocity v "Vehicle speed (flow into port_b)";
  BrakeByWire.Interfaces.RealOutput s(unit="1") "Longitudinal slip, positive when braking"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={0,110})));
  BrakeByWire.Units.DimensionlessRatio mu "Tyre-road friction coefficient";
  BrakeByWire.Units.Force F_x "Tyre force: decelerates the vehicle, spins up the wheel";
  BrakeByWire.Units.Power lossPower "Power dissipated in the contact patch";
equation
  v_rim = port_a.f;
  v = port_b.f;
  s = (v - v_rim)/max(abs(v), v_min);
  mu = sign(s)*(c1*(1 - exp(-c2*abs(s))) - c3*abs(s));
  F_x = mu*F_z;
  port_a.e = -F_x;
  port_b.e = F_x;
  lossPower = F_x*(v - v_rim);
  annotation (Documentation(info="<html><p>mu(s) = c1 (1 - exp(-c2 s)) - c3 s (Burckhardt), odd in s. The force is
<code>F_x = mu F_z</code>; the element dissipates <code>F_x (v - v_rim)</code>.</p></html>"),
    Icon(graphics={Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0}),
                   Line(points={{-60,-40},{60,-40}}, color={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="F_z=%F_z", lineColor={0,0,0})}));
end BurckhardtTyre;
