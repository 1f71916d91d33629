within BrakeByWire.BondGraph.Elements;
model GY "Gyrator: effort at each port = r * flow at the other"
  extends BrakeByWire.Interfaces.TwoPort;
  parameter Real r "Gyrator modulus (effort at one port per flow at the other)";
equation
  port_a.e = -r*port_b.f;
  port_b.e = r*port_a.f;
  annotation (Documentation(info="<html><p>Power conserving. A DC motor is a GY with r = K_t:
torque = K_t * current, back-EMF = K_t * speed.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="GY", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="r=%r", lineColor={0,0,0})}));
end GY;
