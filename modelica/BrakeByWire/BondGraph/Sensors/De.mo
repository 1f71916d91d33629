within BrakeByWire.BondGraph.Sensors;
model De "Effort detector: outputs the effort of its bond, takes no flow"
  extends BrakeByWire.Interfaces.OnePort;
  BrakeByWire.Interfaces.RealOutput y "Effort at the port"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  f = 0;
  y = e;
  annotation (Documentation(info="<html><p>A measurement on a 0-junction (BondLib's De): no power flows into it.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="De"), Line(points={{60,0},{100,0}}, color={0,0,127}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255})}));
end De;
