within BrakeByWire.BondGraph.Nonlinear;
model ContactStiffness "One-sided C element: e = k*max(x - x_0, 0) (caliper with clearance)"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real k(unit="N/m", min=0) "Contact stiffness";
  parameter Real x_0(unit="m", min=0) = 0 "Clearance before contact";
  parameter Real x_start(unit="m") = 0 "Initial displacement";
  Real x(unit="m", start=x_start, fixed=true) "Displacement, the time integral of the flow";
  Real F(unit="N") "Contact force (the port effort)";
  Real energy(unit="J") "Stored elastic energy";
equation
  der(x) = f;
  F = k*max(x - x_0, 0);
  e = F;
  energy = 0.5*k*max(x - x_0, 0)^2;
  annotation (Documentation(info="<html><p>The caliper spring of Eqs 2 and 8d: no force inside the clearance,
linear stiffness once the pads touch. Conservative: <code>energy = k max(x - x_0, 0)^2 / 2</code>.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,30},{60,-30}}, lineColor={0,0,0}), Text(extent={{-50,25},{50,-25}}, textString="C+")}));
end ContactStiffness;
