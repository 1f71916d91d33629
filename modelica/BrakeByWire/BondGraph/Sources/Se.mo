within BrakeByWire.BondGraph.Sources;
model Se "Effort source"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real e0 "Source effort";
  Real power "Power delivered into the bond graph";
equation
  e = e0;
  power = -e*f;
  annotation (Documentation(info="<html><p>Imposes the effort <code>e0</code> whatever the flow.</p></html>"),
    Icon(graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}), Text(extent={{-50,30},{50,-30}}, textString="Se")}));
end Se;
