within BrakeByWire.Interfaces;
partial model TwoPort "Bond-graph element with two power ports"
  PowerPort port_a "First port (flow positive into the element)"
    annotation (Placement(transformation(extent={{-110,-10},{-90,10}})));
  PowerPort port_b "Second port (flow positive into the element)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));
  annotation (Documentation(info="<html><p>Base of the two-port elements (TF, GY and the nonlinear two-ports).
Power in at port_a is <code>port_a.e*port_a.f</code>; power out at port_b is <code>-port_b.e*port_b.f</code>.</p></html>"),
    Icon(graphics={Line(points={{-90,0},{-60,0}}, color={0,0,0}), Line(points={{60,0},{90,0}}, color={0,0,0})}));
end TwoPort;
