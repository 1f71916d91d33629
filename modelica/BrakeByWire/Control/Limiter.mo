within BrakeByWire.Control;
block Limiter "Saturation y = min(max(u, lower), upper)"
  parameter Real lower = -1e60 "Lower limit (-1e60: none)";
  parameter Real upper = 1e60 "Upper limit (1e60: none)";
  BrakeByWire.Interfaces.RealInput u "Signal to limit"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput y "Limited signal"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  assert(upper >= lower, "Limiter: the limits must be consistent (upper >= lower)");
  y = noEvent(if u > upper then upper elseif u < lower then lower else u);
  annotation (Documentation(info="<html><p>The limits of the loops: +/-42 V supply voltage, +/-25 A motor current,
the EHB valve duty ratio in [0, 1]. No event: the signals it limits change only at the samples.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Line(points={{-70,-50},{-30,-50},{30,50},{70,50}}, color={0,0,127}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="upper=%upper", lineColor={0,0,0})}));
end Limiter;
