within BrakeByWire.Interfaces;
connector BooleanInput = input Boolean "Boolean input signal"
  annotation (Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={255,0,255}, fillColor={255,0,255}, fillPattern=FillPattern.Solid)}),
    Diagram(graphics={Polygon(points={{0,50},{100,0},{0,-50},{0,50}}, lineColor={255,0,255}, fillColor={255,0,255}, fillPattern=FillPattern.Solid),
                      Text(extent={{-100,60},{100,110}}, textString="%name", lineColor={255,0,255})}),
    Documentation(info="<html><p>A Boolean signal entering a block: connect it to one BooleanOutput. The controllers use it for switching logic (the EHB's dead band, the clearance approach).</p></html>"));
