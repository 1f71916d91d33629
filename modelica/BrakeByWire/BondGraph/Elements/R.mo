within BrakeByWire.BondGraph.Elements;
model R "Linear resistive element: e = r*f"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real r(min=0) "Resistance (effort per flow)";
  Real lossPower "Dissipated power";
equation
  e = r*f;
  lossPower = e*f;
  annotation (Documentation(info="<html><p>Dissipates <code>lossPower = r*f^2</code>.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="R", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="r=%r", lineColor={0,0,0})}));
end R;
