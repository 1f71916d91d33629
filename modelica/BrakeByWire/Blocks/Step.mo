within BrakeByWire.Blocks;
block Step "Step signal: offset before startTime, offset + height from startTime on"
  parameter Real height = 1 "Height of the step";
  parameter Real offset = 0 "Value before the step";
  parameter BrakeByWire.Units.Time startTime = 0 "Time of the step";
  BrakeByWire.Interfaces.RealOutput y "Step signal"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  y = offset + (if time < startTime then 0 else height);
  annotation (Documentation(info="<html><p>A time event at <code>startTime</code>.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Line(points={{-80,-60},{0,-60},{0,60},{80,60}}, color={0,0,127}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="startTime=%startTime", lineColor={0,0,0})}));
end Step;
