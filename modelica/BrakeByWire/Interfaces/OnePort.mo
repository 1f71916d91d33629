within BrakeByWire.Interfaces;
partial model OnePort "Bond-graph element with one power port"
  PowerPort port "Power port (flow positive into the element)"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  Real e "Effort at the port";
  Real f "Flow into the element";
equation
  e = port.e;
  f = port.f;
  annotation (Documentation(info="<html><p>Base of the one-port elements: <code>e*f</code> is the power the element takes in.</p></html>"),
    Icon(graphics={Line(points={{-90,0},{-60,0}}, color={0,0,0})}));
end OnePort;
