within BrakeByWire.BondGraph.Elements;
model R "Linear resistive element: e = r*f"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real r(min=0) "Resistance (effort per flow)";
  Real lossPower "Dissipated power";
equation
  e = r*f;
  lossPower = e*f;
  annotation (Documentation(info="<html><p>Dissipates <code>lossPower = r*f^2</code>.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,30},{60,-30}}, lineColor={0,0,0}), Text(extent={{-50,25},{50,-25}}, textString="R")}));
end R;
