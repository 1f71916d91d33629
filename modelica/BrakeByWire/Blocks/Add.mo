within BrakeByWire.Blocks;
block Add "Sum of two signals"
  BrakeByWire.Interfaces.RealInput u1 "First summand"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput u2 "Second summand"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.RealOutput y "u1 + u2"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = u1 + u2;
  annotation (Documentation(info="<html><p>y = u1 + u2.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-60,60},{60,-60}}, textString="+"),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255})}));
end Add;
