within BrakeByWire.Blocks;
block Feedback "Difference of two signals: y = u1 - u2 (a reference less a measurement)"
  BrakeByWire.Interfaces.RealInput u1 "Reference"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealInput u2 "Measurement, subtracted"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  BrakeByWire.Interfaces.RealOutput y "u1 - u2"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = u1 - u2;
  annotation (Documentation(info="<html><p>y = u1 - u2: the error of a control loop, with the measurement entering from below.</p></html>"),
    Icon(graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Line(points={{-100,0},{-60,0}}, color={0,0,127}), Line(points={{60,0},{100,0}}, color={0,0,127}),
                   Line(points={{0,-100},{0,-60}}, color={0,0,127}),
                   Text(extent={{-50,40},{50,-40}}, textString="-", lineColor={0,0,127}),
                   Text(extent={{-100,110},{100,70}}, textString="%name", lineColor={0,0,255})}));
end Feedback;
