within BrakeByWire.BondGraph.Sensors;
model Df "Flow detector: outputs the flow of its bond, imposes no effort"
  extends BrakeByWire.Interfaces.OnePort;
  BrakeByWire.Interfaces.RealOutput y "Flow into the port"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  e = 0;
  y = f;
  annotation (Documentation(info="<html><p>A measurement on a 1-junction (BondLib's Df): no power flows into it.
Connected to an outward bond of a 1-junction, <code>y</code> is the junction's common flow.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="Df"), Line(points={{60,0},{100,0}}, color={0,0,127}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255})}));
end Df;
