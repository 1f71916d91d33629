within BrakeByWire.BondGraph.Sources;
model Sf "Flow source"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real f0 "Source flow, delivered out of the source into the bond";
  Real power "Power delivered into the bond graph";
equation
  f = -f0;
  power = -e*f;
  annotation (Documentation(info="<html><p>Imposes the flow <code>f0</code> whatever the effort.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="Sf", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="f0=%f0", lineColor={0,0,0})}));
end Sf;
