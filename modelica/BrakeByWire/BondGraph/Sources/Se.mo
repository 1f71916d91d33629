within BrakeByWire.BondGraph.Sources;
model Se "Effort source"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real e0 "Source effort";
  Real power "Power delivered into the bond graph";
equation
  e = e0;
  power = -e*f;
  annotation (Documentation(info="<html><p>Imposes the effort <code>e0</code> whatever the flow.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="Se", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="e0=%e0", lineColor={0,0,0})}));
end Se;
