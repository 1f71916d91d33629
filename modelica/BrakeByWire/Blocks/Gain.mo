within BrakeByWire.Blocks;
block Gain "Signal times a constant: y = k u"
  parameter Real k = 1 "Gain";
  BrakeByWire.Interfaces.RealInput u "Input"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput y "k u"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = k*u;
  annotation (Documentation(info="<html><p>y = k u.</p></html>"),
    Icon(graphics={Polygon(points={{-100,-100},{-100,100},{100,0},{-100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{40,-40}}, textString="k=%k", lineColor={0,0,127}),
                   Text(extent={{-100,150},{100,110}}, textString="%name", lineColor={0,0,255})}));
end Gain;
