within BrakeByWire.BondGraph.Elements;
model TF "Transformer: flow out of port_b = m * flow into port_a, effort at port_a = m * effort at port_b"
  extends BrakeByWire.Interfaces.TwoPort;
  parameter Real m "Transformer modulus (flow ratio b/a)";
equation
  port_a.e = m*port_b.e;
  -port_b.f = m*port_a.f;
  annotation (Documentation(info="<html><p>Power conserving: <code>port_a.e*port_a.f = -port_b.e*port_b.f</code>.
A gear, screw or piston is a TF.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="TF", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="m=%m", lineColor={0,0,0})}));
end TF;
