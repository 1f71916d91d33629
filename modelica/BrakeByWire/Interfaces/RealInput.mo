within BrakeByWire.Interfaces;
connector RealInput = input Real "Real input signal"
  annotation (Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,127}, fillColor={0,0,127}, fillPattern=FillPattern.Solid)}),
    Diagram(graphics={Polygon(points={{0,50},{100,0},{0,-50},{0,50}}, lineColor={0,0,127}, fillColor={0,0,127}, fillPattern=FillPattern.Solid),
                      Text(extent={{-100,60},{100,110}}, textString="%name", lineColor={0,0,127})}),
    Documentation(info="<html><p>A Real signal entering a block or model: connect it to one RealOutput (or to a RealInput of the enclosing class). It carries a number in SI units, no physical power: in the actuators the commands (valve openings u_b, u_d; motor voltage V_in) and the measured signals fed to the controllers.</p></html>"));
