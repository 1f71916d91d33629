within BrakeByWire.BondGraph.Nonlinear;
model ContactStiffness "One-sided C element: e = k*max(x - x_0, 0) (caliper with clearance)"
  extends BrakeByWire.Interfaces.OnePort;
  parameter BrakeByWire.Units.TranslationalSpringConstant k(min=0) "Contact stiffness";
  parameter BrakeByWire.Units.Length x_0(min=0) = 0 "Clearance before contact";
  parameter BrakeByWire.Units.Length x_start = 0 "Initial displacement";
  BrakeByWire.Units.Length x(start=x_start, fixed=true) "Displacement, the time integral of the flow";
  BrakeByWire.Interfaces.RealOutput F(unit="N") "Contact force (the port effort)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={0,110})));
  BrakeByWire.Units.Energy energy "Stored elastic energy";
equation
  der(x) = f;
  F = k*max(x - x_0, 0);
  e = F;
  energy = 0.5*k*max(x - x_0, 0)^2;
  annotation (Documentation(info="<html><p>The caliper spring of Eqs 2 and 8d: no force inside the clearance,
linear stiffness once the pads touch. Conservative: <code>energy = k max(x - x_0, 0)^2 / 2</code>.</p></html>"),
    Icon(graphics={Text(extent={{-60,40},{60,-40}}, textString="C+", lineColor={0,0,0}),
                   Text(extent={{-100,100},{100,50}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-50},{100,-100}}, textString="k=%k", lineColor={0,0,0})}));
end ContactStiffness;
