within BrakeByWire.BondGraph.Elements;
model MTF "Modulated transformer: the modulus is an input signal"
  extends BrakeByWire.Interfaces.TwoPort;
  BrakeByWire.Interfaces.RealInput m "Transformer modulus (flow ratio b/a)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
equation
  port_a.e = m*port_b.e;
  -port_b.f = m*port_a.f;
  annotation (Documentation(info="<html><p>As <a href=\"modelica://BrakeByWire.BondGraph.Elements.TF\">TF</a> with a time-varying modulus; still power conserving.</p></html>"),
    Icon(graphics={Text(extent={{-50,30},{50,-30}}, textString="MTF")}));
end MTF;
