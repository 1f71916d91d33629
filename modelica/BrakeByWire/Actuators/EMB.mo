within BrakeByWire.Actuators;
model EMB "Electro-mechanical brake (Eqs 8a-8d with LuGre friction, Eq 10)"
  parameter BrakeByWire.Units.Inductance L_m(min=0) = 5.6e-5 "Motor inductance (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Resistance R_m(min=0) = 5e-2 "Motor resistance (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.MomentOfInertia J_m(min=0) = 2.9e-4 "Moment of inertia of motor, gears and screw (Table 1 initial; Table 1 prints kg m^2 s^-2)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.RotationalDampingConstant D_m(min=0) = 9e-3 "Viscous friction of the drive train (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.LeadPerAngle N_s(min=0) = 6.37e-4 "Screw lead per radian (Table 1 initial N_s; only N_s*N_p enters)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.DimensionlessRatio N_p(min=0) = 4.14e-2 "Gear reduction (Table 1 initial N_p, bounds 6/266..18/266; only N_s*N_p enters)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.TranslationalSpringConstant K_cal(min=0) = 3.35e7 "Caliper stiffness (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.ElectricalTorqueConstant K_t(min=0) = 6.97e-2 "Motor torque and back-EMF constant (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Length x_0(min=0) = 0.15e-3 "Caliper clearance (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.RotationalSpringConstant sigma_0(min=0) = 1e3 "LuGre bristle stiffness (estimate: bristle mode about 300 Hz)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.RotationalDampingConstant sigma_1(min=0) = 1.077 "LuGre bristle damping (estimate: 2 sqrt(sigma_0 J_m) at the initial J_m)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.RotationalDampingConstant sigma_2(min=0) = 0 "LuGre viscous coefficient (estimate: D_m carries the viscous friction)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.AngularVelocity omega_s(min=0) = 0.5 "LuGre Stribeck speed (estimate)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.DimensionlessRatio j(min=0) = 2 "LuGre Stribeck shape exponent (estimate: Gaussian)" annotation (Dialog(group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.Torque C(min=0) = 0.0304 "Coulomb torque at no load, Eq 10d (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.TorquePerForce G(min=0) = 1.17e-5 "Coulomb and static torque per clamp force, Eq 10d (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.Torque tau_s(min=0) = 0.0379 "Static friction torque at no load (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));

  BrakeByWire.Interfaces.RealInput V_in(unit="V") "Motor voltage"
    annotation (Placement(transformation(extent={{-130,-10},{-110,10}}), iconTransformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput F_cl(unit="N") "Clamp force"
    annotation (Placement(transformation(extent={{100,25},{120,45}}), iconTransformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput P_usage(unit="W") "Electrical power drawn, V_in*I_m"
    annotation (Placement(transformation(extent={{100,-30},{120,-10}}), iconTransformation(extent={{100,20},{120,40}})));
  BrakeByWire.Interfaces.RealOutput E_usage(unit="J", start=0, fixed=true, nominal=10) "Electrical energy drawn, the integral of P_usage"
    annotation (Placement(transformation(extent={{100,-60},{120,-40}}), iconTransformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput I_m(unit="A") "Motor current (measured)"
    annotation (Placement(transformation(extent={{100,80},{120,100}}), iconTransformation(extent={{100,-40},{120,-20}})));
  BrakeByWire.Interfaces.RealOutput omega_m(unit="rad/s") "Motor speed (measured)"
    annotation (Placement(transformation(extent={{100,55},{120,75}}), iconTransformation(extent={{100,-70},{120,-50}})));

  BrakeByWire.Actuators.Components.MotorDrive drive(L_m=L_m, R_m=R_m, J_m=J_m, D_m=D_m, N=N_s*N_p, K_t=K_t,
    sigma_0=sigma_0, sigma_1=sigma_1, sigma_2=sigma_2, omega_s=omega_s, j=j, C=C, G=G, tau_s=tau_s)
    "Motor, drive train and screw"
    annotation (Placement(transformation(extent={{-60,-20},{-20,20}})));
  BrakeByWire.BondGraph.Nonlinear.ContactStiffness caliper(k=K_cal, x_0=x_0, x(nominal=5e-4)) "Caliper contact stiffness K_cal with clearance x_0"
    annotation (Placement(transformation(extent={{0,-10},{20,10}})));

  BrakeByWire.Units.Power P_source = drive.supply.power "Power delivered by all sources";
  BrakeByWire.Units.Power P_loss = drive.P_loss "Power dissipated by all dissipative elements";
  BrakeByWire.Units.Energy E_stored = drive.E_stored + caliper.energy "Energy held by all storage elements";
equation
  // Parameter checks, made once at initialization: the physical range of every parameter (Table 1's
  // bounds are the optimizer's search box, not a limit of the model: orchestrator.physics.parameters).
  assert(L_m > 0, "EMB: L_m (motor inductance) must be positive");
  assert(R_m > 0, "EMB: R_m (motor resistance) must be positive");
  assert(J_m > 0, "EMB: J_m (moment of inertia of motor, gears and screw) must be positive");
  assert(D_m > 0, "EMB: D_m (viscous friction of the drive train) must be positive");
  assert(N_s > 0, "EMB: N_s (screw lead per radian) must be positive");
  assert(N_p > 0, "EMB: N_p (gear reduction) must be positive");
  assert(K_cal > 0, "EMB: K_cal (caliper stiffness) must be positive");
  assert(K_t > 0, "EMB: K_t (motor torque and back-EMF constant) must be positive");
  assert(x_0 >= 0, "EMB: x_0 (caliper clearance) must be zero or positive");
  assert(sigma_0 >= 0, "EMB: sigma_0 (bristle stiffness) must be zero (friction off) or positive");
  assert(sigma_1 >= 0, "EMB: sigma_1 (bristle damping) must be zero or positive");
  assert(sigma_2 >= 0, "EMB: sigma_2 (viscous coefficient) must be zero or positive");
  assert(omega_s > 0, "EMB: omega_s (Stribeck speed) must be positive");
  assert(j > 0, "EMB: j (Stribeck exponent) must be positive");
  assert(C >= 0, "EMB: C (Coulomb torque) must be zero or positive");
  assert(G >= 0, "EMB: G (load growth of the friction torque) must be zero or positive");
  assert(tau_s >= 0, "EMB: tau_s (static friction torque) must be zero or positive");
  connect(V_in, drive.V_in) annotation (Line(points={{-120,0},{-64,0}}, color={0,0,127}));
  connect(drive.port_b, caliper.port) annotation (Line(points={{-20,0},{0,0}}, color={0,0,0}));
  connect(caliper.F, F_cl) annotation (Line(points={{10,11},{10,35},{110,35}}, color={0,0,127}));
  connect(caliper.F, drive.F_n) annotation (Line(points={{10,11},{10,35},{30,35},{30,-40},{-40,-40},{-40,-24}}, color={0,0,127}));
  connect(drive.I_m, I_m) annotation (Line(points={{-46.2,22},{-46.2,90},{110,90}}, color={0,0,127}));
  connect(drive.omega_m, omega_m) annotation (Line(points={{-32.8,22},{-32.8,65},{110,65}}, color={0,0,127}));
  P_usage = V_in*I_m;
  der(E_usage) = P_usage;
  annotation (
    Documentation(info="<html>
<p>A DC motor drives the caliper through a planetary gear and a ball screw (Figure 1b, Figure 2b).
States: winding flux L_m I_m, rotor momentum J_m omega_m, LuGre bristle deflection z, caliper travel X_cal, and E_usage.</p>
<p>Defaults are Table 1's initial EMB set, bounds Table 1's; x_0 and the LuGre constants are in the <a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide</a>.</p>
<p>Power balance: P_source = P_loss + der(E_stored).</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={230,240,255}, fillPattern=FillPattern.Solid),
                   Ellipse(extent={{-86,30},{-36,-30}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-80,22},{-42,-22}}, textString="M", lineColor={0,0,0}),
                   Rectangle(extent={{-36,10},{-20,-10}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
                   Line(points={{-20,0},{-14,12},{-4,-12},{6,12},{16,-12},{26,12},{36,-12},{46,0},{56,0}}, color={0,0,0}),
                   Rectangle(extent={{56,34},{66,-34}}, lineColor={0,0,0}, fillColor={80,80,80}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{70,80},{82,-80}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,90},{60,52}}, textString="EMB", lineColor={0,0,0}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="K_t=%K_t", lineColor={0,0,0})}),
    experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-3));
end EMB;
