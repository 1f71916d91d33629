within BrakeByWire.Interfaces;
connector PowerPort "Bond-graph power port: effort and flow (flow positive into the element)"
  Real e "Effort (voltage, torque, force or pressure)";
  flow Real f "Flow into the element (current, angular velocity, velocity or volume flow)";
  annotation (Documentation(info="<html>
<p>One bond end. Connecting two ports is a bond: the efforts are equal and the flows sum to zero, so the
power <code>e*f</code> leaving one element enters the other. The physical domain is set by the element, not
by the connector, as in bond-graph practice.</p></html>"),
    Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid)}),
    Diagram(graphics={Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0}, fillColor={0,0,0}, fillPattern=FillPattern.Solid),
                      Text(extent={{-100,50},{100,100}}, textString="%name", lineColor={0,0,0})}));
end PowerPort;
