within BrakeByWire.BondGraph.Sources;
model MSe "Modulated effort source"
  extends BrakeByWire.Interfaces.OnePort;
  BrakeByWire.Interfaces.RealInput u "Source effort"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
  Real power "Power delivered into the bond graph";
equation
  e = u;
  power = -e*f;
  annotation (Documentation(info="<html><p>Imposes the effort given by the input signal <code>u</code>.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="MSe", lineColor={0,0,0}),
                   Text(extent={{-100,-45},{100,-72}}, textString="%name", lineColor={0,0,255})}));
end MSe;
