within BrakeByWire.Actuators;
model EHB "Electro-hydraulic brake with build and dump valves (Eqs 1-4)"
  parameter BrakeByWire.Units.Volume V_cyl(min=0) = 1.6e-5 "Cylinder fluid volume (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Area S_b(min=0) = 4.0e-7 "Build valve area when fully open (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Area S_p(min=0) = 1.6e-3 "Piston area (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Mass m_p(min=0) = 1.973 "Piston and pad mass (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.TranslationalSpringConstant K_cal(min=0) = 4.3e7 "Caliper stiffness (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Area S_d(min=0) = 4e-7 "Dump valve area when fully open (estimate: same as S_b)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.Pressure P_in(min=0) = 10e6 "Supply pressure (estimate, physical range 8-16 MPa)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.DimensionlessRatio C_d(min=0) = 0.62 "Valve discharge coefficient (estimate: sharp-edged orifice)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.Density rho(min=0) = 850 "Brake fluid density (estimate: hydraulic oil default)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.BulkModulus beta_hf(min=0) = 1.4e9 "Bulk modulus of the brake fluid (estimate)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.TranslationalDampingConstant b_p(min=0) = 2e3 "Pad damping (estimate: damping ratio about 0.1 on K_cal)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.Length x_0(min=0) = 0.15e-3 "Caliper clearance (estimate: as the EMB)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.Pressure dp_smooth(min=0) = 1e3 "Pressure drop below which the orifice law turns linear (numerical choice)" annotation (Dialog(tab="Numerics", group="Regularization"));

  BrakeByWire.Interfaces.RealInput u_b(unit="1", min=0, max=1) "Build valve duty ratio (0 closed .. 1 open)"
    annotation (Placement(transformation(extent={{-130,50},{-110,70}}), iconTransformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput u_d(unit="1", min=0, max=1) "Dump valve duty ratio (0 closed .. 1 open)"
    annotation (Placement(transformation(extent={{-130,-30},{-110,-10}}), iconTransformation(extent={{-140,-40},{-100,0}})));
  BrakeByWire.Interfaces.RealOutput F_cl(unit="N") "Clamp force K_cal max(x_cal - x_0, 0)"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput P_usage(unit="W") "Valve losses, Eqs 25a + 25b"
    annotation (Placement(transformation(extent={{100,20},{120,40}})));
  BrakeByWire.Interfaces.RealOutput E_usage(unit="J", start=0, fixed=true, nominal=10) "Energy used, the integral of P_usage"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput P_cyl(unit="Pa") "Cylinder pressure (measured), Eq 4"
    annotation (Placement(transformation(extent={{100,-40},{120,-20}})));

  BrakeByWire.BondGraph.Sources.Se supply(e0=P_in) "High-pressure supply P_in"
    annotation (Placement(transformation(extent={{-70,-10},{-90,10}})));
  BrakeByWire.BondGraph.Junctions.J1 buildLine(nIn=1, nOut=2) "Build line: common flow through the build valve"
    annotation (Placement(transformation(extent={{-65,-10},{-45,10}})));
  BrakeByWire.BondGraph.Nonlinear.TurbulentOrifice buildValve(C_d=C_d, S=S_b, rho=rho, dp_smooth=dp_smooth) "Build valve"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-51,40})));
  BrakeByWire.BondGraph.Junctions.J0 cylinder(n=5) "Cylinder chamber: common pressure P_cyl"
    annotation (Placement(transformation(extent={{-35,-10},{-15,10}})));
  BrakeByWire.BondGraph.Elements.C fluid(c=V_cyl/beta_hf, q(nominal=1e-7)) "Fluid compliance V_cyl/beta_hf"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-25,40})));
  BrakeByWire.BondGraph.Nonlinear.TurbulentOrifice dumpValve(C_d=C_d, S=S_d, rho=rho, dp_smooth=dp_smooth) "Dump valve to the tank (0 Pa gauge)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-25,-40})));
  BrakeByWire.BondGraph.Sensors.De pressure "Cylinder pressure P_cyl (effort of the chamber junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={5,-40})));
  BrakeByWire.BondGraph.Elements.TF piston(m=1/S_p) "Piston: pad speed per volume flow, 1/S_p"
    annotation (Placement(transformation(extent={{10,-10},{30,10}})));
  BrakeByWire.BondGraph.Junctions.J1 pad(nIn=1, nOut=3) "Pad: common speed"
    annotation (Placement(transformation(extent={{35,-10},{55,10}})));
  BrakeByWire.BondGraph.Elements.I padMass(i=m_p, p(nominal=1e-2)) "Piston and pad mass m_p"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={49,40})));
  BrakeByWire.BondGraph.Elements.R padDamping(r=b_p) "Pad damping b_p"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={49,-40})));
  BrakeByWire.BondGraph.Nonlinear.ContactStiffness caliper(k=K_cal, x_0=x_0, x(nominal=5e-4)) "Caliper stiffness K_cal with clearance x_0"
    annotation (Placement(transformation(extent={{65,-10},{85,10}})));

  BrakeByWire.Units.Power P_source = supply.power "Power delivered by the supply";
  BrakeByWire.Units.Power P_loss = buildValve.lossPower + dumpValve.lossPower + padDamping.lossPower "Power dissipated by all dissipative elements";
  BrakeByWire.Units.Energy E_stored = fluid.energy + padMass.energy + caliper.energy "Energy held by all storage elements";
equation
  // Parameter checks, made once at initialization: the physical range of every parameter (Table 1's
  // bounds are the optimizer's search box, not a limit of the model: orchestrator.physics.parameters).
  assert(V_cyl > 0, "EHB: V_cyl (cylinder fluid volume) must be positive");
  assert(S_b > 0, "EHB: S_b (build valve area when fully open) must be positive");
  assert(S_p > 0, "EHB: S_p (piston area) must be positive");
  assert(m_p > 0, "EHB: m_p (piston and pad mass) must be positive");
  assert(K_cal > 0, "EHB: K_cal (caliper stiffness) must be positive");
  assert(S_d > 0, "EHB: S_d (dump valve area) must be positive");
  assert(P_in > 0, "EHB: P_in (supply pressure) must be positive");
  assert(C_d > 0 and C_d <= 1, "EHB: C_d (discharge coefficient) must lie within 0 < C_d <= 1");
  assert(rho > 0, "EHB: rho (fluid density) must be positive");
  assert(beta_hf > 0, "EHB: beta_hf (bulk modulus) must be positive");
  assert(b_p >= 0, "EHB: b_p (pad damping) must be zero or positive");
  assert(x_0 >= 0, "EHB: x_0 (caliper clearance) must be zero or positive");
  assert(dp_smooth > 0, "EHB: dp_smooth (orifice smoothing pressure) must be positive");
  connect(u_b, buildValve.u) annotation (Line(points={{-120,60},{-90.5,60},{-90.5,40},{-61,40}}, color={0,0,127}));
  connect(u_d, dumpValve.u) annotation (Line(points={{-120,-20},{-105,-20},{-105,-65},{-10,-65},{-10,-40},{-15,-40}}, color={0,0,127}));
  connect(supply.port, buildLine.portsIn[1]) annotation (Line(points={{-70,0},{-59,0}}, color={0,0,0}));
  connect(buildLine.portsOut[1], buildValve.port) annotation (Line(points={{-51,0},{-51,30}}, color={0,0,0}));
  connect(buildLine.portsOut[2], cylinder.ports[1]) annotation (Line(points={{-51,0},{-25,0}}, color={0,0,0}));
  connect(cylinder.ports[2], fluid.port) annotation (Line(points={{-25,0},{-25,30}}, color={0,0,0}));
  connect(cylinder.ports[3], dumpValve.port) annotation (Line(points={{-25,0},{-25,-30}}, color={0,0,0}));
  connect(cylinder.ports[4], piston.port_a) annotation (Line(points={{-25,0},{10,0}}, color={0,0,0}));
  connect(piston.port_b, pad.portsIn[1]) annotation (Line(points={{30,0},{41,0}}, color={0,0,0}));
  connect(pad.portsOut[1], padMass.port) annotation (Line(points={{49,0},{49,30}}, color={0,0,0}));
  connect(pad.portsOut[2], padDamping.port) annotation (Line(points={{49,0},{49,-30}}, color={0,0,0}));
  connect(pad.portsOut[3], caliper.port) annotation (Line(points={{49,0},{65,0}}, color={0,0,0}));
  connect(caliper.F, F_cl) annotation (Line(points={{75,11},{75,60},{110,60}}, color={0,0,127}));
  connect(cylinder.ports[5], pressure.port) annotation (Line(points={{-25,0},{5,0},{5,-30}}, color={0,0,0}));
  connect(pressure.y, P_cyl) annotation (Line(points={{5,-51},{5,-60},{95,-60},{95,-30},{110,-30}}, color={0,0,127}));
  P_usage = buildValve.lossPower + dumpValve.lossPower;
  der(E_usage) = P_usage;
  annotation (
    Documentation(info="<html>
<p>A supply at P_in feeds the cylinder chamber through the build valve; the dump valve drains it to the tank
(Figure 1a, Figure 2a). The chamber pressure acts on the piston (area S_p), which moves the pad against damping
and the caliper stiffness. States: fluid volume q_cyl (P_cyl = beta_hf/V_cyl q_cyl, Eq 4), pad momentum p_p,
pad travel x_cal (Eqs 1-3), and E_usage.</p>
<p>P_usage is the valve loss of Eqs 25a-25b. The orifice law is regularized so that the flow can reverse
(errata to Eq 1). The clamp force is K_cal max(x_cal - x_0, 0), the spring term of Eq 2.</p>
<p>Power balance: P_source = P_loss + der(E_stored).</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={255,235,230}, fillPattern=FillPattern.Solid),
                   Line(points={{-100,0},{-70,0}}, color={255,120,100}, thickness=2),
                   Rectangle(extent={{-70,40},{20,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{-70,40},{-10,-40}}, lineColor={0,0,0}, fillColor={255,170,150}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{-10,40},{0,-40}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{0,6},{56,-6}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{56,34},{66,-34}}, lineColor={0,0,0}, fillColor={80,80,80}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{70,80},{82,-80}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,90},{60,52}}, textString="EHB", lineColor={0,0,0}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="K_cal=%K_cal", lineColor={0,0,0})}),
    experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-3));
end EHB;
