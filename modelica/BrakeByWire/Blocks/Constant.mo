within BrakeByWire.Blocks;
block Constant "Constant signal y = k"
  parameter Real k = 0 "Value of the output";
  BrakeByWire.Interfaces.RealOutput y "k"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = k;
  annotation (Documentation(info="<html><p>y = k.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="k=%k", lineColor={0,0,127}),
                   Text(extent={{-100,150},{100,110}}, textString="%name", lineColor={0,0,255})}));
end Constant;
