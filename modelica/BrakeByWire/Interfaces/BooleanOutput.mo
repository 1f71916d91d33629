within BrakeByWire.Interfaces;
connector BooleanOutput = output Boolean "Boolean output signal"
  annotation (Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
    Diagram(graphics={Polygon(points={{-100,50},{0,0},{-100,-50},{-100,50}}, lineColor={255,0,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                      Text(extent={{-100,60},{100,110}}, textString="%name", lineColor={255,0,255})}),
    Documentation(info="<html><p>A Boolean signal leaving a block, read by any number of BooleanInputs (the controllers' switching conditions).</p></html>"));
