within BrakeByWire.Interfaces;
connector RealOutput = output Real "Real output signal"
  annotation (Icon(graphics={Polygon(points={{-100,100},{100,0},{-100,-100},{-100,100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid)}),
    Diagram(graphics={Polygon(points={{-100,50},{0,0},{-100,-50},{-100,50}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                      Text(extent={{-100,60},{100,110}}, textString="%name", lineColor={0,0,127})}),
    Documentation(info="<html><p>A Real signal leaving a block or model, read by any number of RealInputs. The actuators' outputs (clamp force F_cl, power P_usage, energy E_usage and the measured currents, speeds and pressures) are RealOutputs, in SI units.</p></html>"));
