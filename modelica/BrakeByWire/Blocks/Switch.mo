within BrakeByWire.Blocks;
block Switch "Switch between two signals: y = u1 while u2 is true, u3 otherwise"
  BrakeByWire.Interfaces.RealInput u1 "Output while u2 is true"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.BooleanInput u2 "Selects u1 (true) or u3 (false)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealInput u3 "Output while u2 is false"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.RealOutput y "u1 or u3"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = if u2 then u1 else u3;
  annotation (Documentation(info="<html><p>y = if u2 then u1 else u3, as the MSL's Logical.Switch.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Line(points={{-100,60},{-40,60}}, color={0,0,127}), Line(points={{-100,-60},{-40,-60}}, color={0,0,127}),
                   Line(points={{-40,60},{40,0},{100,0}}, color={0,0,127}),
                   Line(points={{-100,0},{-10,0},{-10,30}}, color={255,0,255}),
                   Text(extent={{-100,150},{100,110}}, textString="%name", lineColor={0,0,255})}));
end Switch;
