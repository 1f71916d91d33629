within BrakeByWire.BondGraph.Sources;
model Sf "Flow source"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real f0 "Source flow, delivered out of the source into the bond";
  Real power "Power delivered into the bond graph";
equation
  f = -f0;
  power = -e*f;
  annotation (Documentation(info="<html><p>Imposes the flow <code>f0</code> whatever the effort.</p></html>"),
    Icon(graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}), Text(extent={{-50,30},{50,-30}}, textString="Sf")}));
end Sf;
