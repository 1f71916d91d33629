within BrakeByWire.BondGraph.Elements;
model I "Linear inertial element: f = p/i"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real i(min=0) "Inertance (mass, inertia or inductance)";
  parameter Real p_start = 0 "Initial generalized momentum";
  Real p(start=p_start, fixed=true) "Generalized momentum, the time integral of the effort";
  Real energy "Stored energy";
equation
  der(p) = e;
  f = p/i;
  energy = p^2/(2*i);
  annotation (Documentation(info="<html><p>Stores <code>energy = p^2/(2 i)</code>.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="I", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="i=%i", lineColor={0,0,0})}));
end I;
