within BrakeByWire.BondGraph.Elements;
model C "Linear capacitive (compliance) element: e = q/c"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real c(min=0) "Compliance (displacement per effort)";
  parameter Real q_start = 0 "Initial displacement";
  Real q(start=q_start, fixed=true) "Generalized displacement, the time integral of the flow";
  Real energy "Stored energy";
equation
  der(q) = f;
  e = q/c;
  energy = q^2/(2*c);
  annotation (Documentation(info="<html><p>Stores <code>energy = q^2/(2 c)</code>. A spring of stiffness k is a C element with c = 1/k.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="C", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="c=%c", lineColor={0,0,0})}));
end C;
