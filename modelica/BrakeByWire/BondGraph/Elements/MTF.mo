within BrakeByWire.BondGraph.Elements;
model MTF "Modulated transformer: the modulus is an input signal"
  extends BrakeByWire.Interfaces.TwoPort;
  BrakeByWire.Interfaces.RealInput m "Transformer modulus (flow ratio b/a)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
equation
  port_a.e = m*port_b.e;
  -port_b.f = m*port_a.f;
  annotation (Documentation(info="<html><p>As <a href=\"modelica://BrakeByWire.BondGraph.Elements.TF\">TF</a> with a time-varying modulus; still power conserving.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="MTF", lineColor={0,0,0}),
                   Text(extent={{-100,-45},{100,-72}}, textString="%name", lineColor={0,0,255})}));
end MTF;
