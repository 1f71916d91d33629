within BrakeByWire.Actuators;
model EWB "Electronic wedge brake (Eqs 9a-9h with LuGre friction, Eq 10)"
  parameter BrakeByWire.Units.Inductance L_m(min=0) = 5.6e-5 "Motor inductance (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Resistance R_m(min=0) = 5e-2 "Motor resistance (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.MomentOfInertia J_m(min=0) = 2.9e-4 "Moment of inertia of motor, gears and screw (Table 1 initial; Table 1 prints kg m^2 s^-2)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.RotationalDampingConstant D_m(min=0) = 9e-3 "Viscous friction of the drive train (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.LeadPerAngle N_s(min=0) = 4.77e-4 "Screw lead per radian (Table 1 initial N_s; 3 mm lead in the first author's model)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.DimensionlessRatio N_p(min=0) = 4.17e-2 "Gear reduction (Table 1 initial N_p, bounds 6/266..18/266; 1/24 in the first author's model)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.TranslationalSpringConstant K_cal(min=0) = 3.35e7 "Caliper and wedge-to-disc stiffness (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.ElectricalTorqueConstant K_t(min=0) = 6.97e-2 "Motor torque and back-EMF constant (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Angle alpha(min=0, max=1.5707963267948966) = 0.17453292519943295 "Wedge angle (Table 1 initial, 10 deg; bounds 10..24.5 deg)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Mass m_w(min=0) = 0.3 "Wedge mass (Table 1 initial)" annotation (Dialog(group="Table 1 (optimized by the paper)"));
  parameter BrakeByWire.Units.Length x_0(min=0) = 0 "Pad clearance in the normal direction (Eqs 9e and 9g carry none)" annotation (Dialog(group="Other"));
  parameter BrakeByWire.Units.DimensionlessRatio mu_cal(min=0) = 0.35 "Friction coefficient between pad and disc (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.TranslationalSpringConstant K_ax(min=0) = 7.5e8 "Axial stiffness of the shaft (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.TranslationalDampingConstant D_ax(min=0) = 9.3279e-5 "Axial damping of the shaft (first author's model)" annotation (Dialog(group="First author's model (docs/parameters.md)"));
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
  BrakeByWire.Interfaces.RealOutput F_cl(unit="N") "Clamp (normal) force K_cal X_w tan(alpha)"
    annotation (Placement(transformation(extent={{100,35},{120,55}}), iconTransformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput P_usage(unit="W") "Electrical power drawn, V_in*I_m"
    annotation (Placement(transformation(extent={{100,-30},{120,-10}}), iconTransformation(extent={{100,20},{120,40}})));
  BrakeByWire.Interfaces.RealOutput E_usage(unit="J", start=0, fixed=true, nominal=10) "Electrical energy drawn, the integral of P_usage"
    annotation (Placement(transformation(extent={{100,-60},{120,-40}}), iconTransformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput I_m(unit="A") "Motor current (measured)"
    annotation (Placement(transformation(extent={{100,80},{120,100}}), iconTransformation(extent={{100,-40},{120,-20}})));
  BrakeByWire.Interfaces.RealOutput omega_m(unit="rad/s") "Motor speed (measured)"
    annotation (Placement(transformation(extent={{100,58},{120,78}}), iconTransformation(extent={{100,-70},{120,-50}})));

  BrakeByWire.Actuators.Components.MotorDrive drive(L_m=L_m, R_m=R_m, J_m=J_m, D_m=D_m, N=N_s*N_p, K_t=K_t,
    sigma_0=sigma_0, sigma_1=sigma_1, sigma_2=sigma_2, omega_s=omega_s, j=j, C=C, G=G, tau_s=tau_s)
    "Motor, drive train and screw"
    annotation (Placement(transformation(extent={{-90,-20},{-50,20}})));
  BrakeByWire.BondGraph.Junctions.J0 shaftEnd(n=3) "Shaft end: common axial force F_m (Eq 9c)"
    annotation (Placement(transformation(extent={{-45,-10},{-25,10}})));
  BrakeByWire.BondGraph.Junctions.J1 shaftCompliance(nIn=1, nOut=2) "Axial deflection rate of the shaft, dq_ax/dt (Eq 9b)"
    annotation (Placement(transformation(extent={{-45,-45},{-25,-25}})));
  BrakeByWire.BondGraph.Elements.C shaftStiffness(c=1/K_ax, q(nominal=2e-6)) "Axial shaft stiffness K_ax"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-31,-70})));
  BrakeByWire.BondGraph.Elements.R shaftDamping(r=D_ax) "Axial shaft damping D_ax"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-10,-70})));
  BrakeByWire.BondGraph.Elements.TF incline(m=cos(alpha)) "Shaft along the incline to wedge travel: V_w = cos(alpha) * shaft speed"
    annotation (Placement(transformation(extent={{-20,-10},{0,10}})));
  BrakeByWire.BondGraph.Junctions.J1 wedgeTravel(nIn=1, nOut=2) "Wedge travel: common speed V_w"
    annotation (Placement(transformation(extent={{10,-10},{30,10}})));
  BrakeByWire.BondGraph.Elements.I wedgeMass(i=m_w*(1 + tan(alpha)^2), p(nominal=5e-4)) "Wedge inertia on its travel and normal motion, m_w (1 + tan^2 alpha)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={24,40})));
  BrakeByWire.BondGraph.Nonlinear.Wedge wedge(alpha=alpha, mu_cal=mu_cal) "Self-reinforcing wedge"
    annotation (Placement(transformation(extent={{35,-10},{55,10}})));
  BrakeByWire.BondGraph.Nonlinear.ContactStiffness caliper(k=K_cal, x_0=x_0, x(nominal=3e-4)) "Caliper and pad stiffness K_cal (normal direction)"
    annotation (Placement(transformation(extent={{65,-10},{85,10}})));

  BrakeByWire.Units.Length X_w = caliper.x/tan(alpha) "Wedge travel";
  BrakeByWire.Units.Force F_B = wedge.F_B "Braking (friction) force on the disc, Eq 9g";
  BrakeByWire.Units.Power P_source = drive.supply.power + wedge.discPower "Power delivered by all sources (supply and disc friction)";
  BrakeByWire.Units.Power P_loss = drive.P_loss + shaftDamping.lossPower "Power dissipated by all dissipative elements";
  BrakeByWire.Units.Energy E_stored = drive.E_stored + shaftStiffness.energy + wedgeMass.energy + caliper.energy "Energy held by all storage elements";
equation
  // Parameter checks, made once at initialization: the physical range of every parameter (Table 1's
  // bounds are the optimizer's search box, not a limit of the model: orchestrator.physics.parameters).
  assert(L_m > 0, "EWB: L_m (motor inductance) must be positive");
  assert(R_m > 0, "EWB: R_m (motor resistance) must be positive");
  assert(J_m > 0, "EWB: J_m (moment of inertia of motor, gears and screw) must be positive");
  assert(D_m > 0, "EWB: D_m (viscous friction of the drive train) must be positive");
  assert(N_s > 0, "EWB: N_s (screw lead per radian) must be positive");
  assert(N_p > 0, "EWB: N_p (gear reduction) must be positive");
  assert(K_cal > 0, "EWB: K_cal (caliper and wedge-to-disc stiffness) must be positive");
  assert(K_t > 0, "EWB: K_t (motor torque and back-EMF constant) must be positive");
  assert(alpha > 0 and alpha < 1.5707963267948966,
    "EWB: alpha (wedge angle) must lie within 0 < alpha < pi/2 rad");
  assert(m_w > 0, "EWB: m_w (wedge mass) must be positive");
  assert(x_0 >= 0, "EWB: x_0 (pad clearance) must be zero or positive");
  assert(mu_cal >= 0, "EWB: mu_cal (pad friction coefficient) must be zero or positive");
  assert(K_ax > 0, "EWB: K_ax (shaft axial stiffness) must be positive");
  assert(D_ax >= 0, "EWB: D_ax (shaft axial damping) must be zero or positive");
  assert(sigma_0 >= 0, "EWB: sigma_0 (bristle stiffness) must be zero (friction off) or positive");
  assert(sigma_1 >= 0, "EWB: sigma_1 (bristle damping) must be zero or positive");
  assert(sigma_2 >= 0, "EWB: sigma_2 (viscous coefficient) must be zero or positive");
  assert(omega_s > 0, "EWB: omega_s (Stribeck speed) must be positive");
  assert(j > 0, "EWB: j (Stribeck exponent) must be positive");
  assert(C >= 0, "EWB: C (Coulomb torque) must be zero or positive");
  assert(G >= 0, "EWB: G (load growth of the friction torque) must be zero or positive");
  assert(tau_s >= 0, "EWB: tau_s (static friction torque) must be zero or positive");
  connect(V_in, drive.V_in) annotation (Line(points={{-120,0},{-94,0}}, color={0,0,127}));
  connect(drive.port_b, shaftEnd.ports[1]) annotation (Line(points={{-50,0},{-35,0}}, color={0,0,0}));
  connect(shaftEnd.ports[2], shaftCompliance.portsIn[1]) annotation (Line(points={{-35,0},{-35,-20},{-45,-20},{-45,-35},{-39,-35}}, color={0,0,0}));
  connect(shaftCompliance.portsOut[1], shaftStiffness.port) annotation (Line(points={{-31,-35},{-31,-60}}, color={0,0,0}));
  connect(shaftCompliance.portsOut[2], shaftDamping.port) annotation (Line(points={{-31,-35},{-10,-35},{-10,-60}}, color={0,0,0}));
  connect(shaftEnd.ports[3], incline.port_a) annotation (Line(points={{-35,0},{-20,0}}, color={0,0,0}));
  connect(incline.port_b, wedgeTravel.portsIn[1]) annotation (Line(points={{0,0},{16,0}}, color={0,0,0}));
  connect(wedgeTravel.portsOut[1], wedgeMass.port) annotation (Line(points={{24,0},{24,30}}, color={0,0,0}));
  connect(wedgeTravel.portsOut[2], wedge.port_a) annotation (Line(points={{24,0},{35,0}}, color={0,0,0}));
  connect(wedge.port_b, caliper.port) annotation (Line(points={{55,0},{65,0}}, color={0,0,0}));
  connect(caliper.F, F_cl) annotation (Line(points={{75,11},{75,45},{110,45}}, color={0,0,127}));
  connect(caliper.F, drive.F_n) annotation (Line(points={{75,11},{75,20},{90,20},{90,-90},{-70,-90},{-70,-24}}, color={0,0,127}));
  connect(drive.I_m, I_m) annotation (Line(points={{-76.2,22},{-76.2,90},{110,90}}, color={0,0,127}));
  connect(drive.omega_m, omega_m) annotation (Line(points={{-62.8,22},{-62.8,68},{110,68}}, color={0,0,127}));
  P_usage = V_in*I_m;
  der(E_usage) = P_usage;
  annotation (
    Documentation(info="<html>
<p>The motor drives a wedge through a planetary gear, a roller screw and an axially compliant shaft (Figure 1c, Figure 2c).
Friction between pad and disc drags the wedge further in (self-reinforcement): with mu_cal &gt; tan(alpha), as in Table 1's
initial set, the wedge has negative stiffness and the open loop is unstable.</p>
<p>States: winding flux, rotor momentum, LuGre z, shaft deflection q_ax, wedge momentum, pad normal travel
X_cal = X_w tan(alpha), and E_usage. Eq 9h mixes X_w and X_cal; here the normal force is K_cal max(X_w tan(alpha) - x_0, 0),
which with the default x_0 = 0 is Eq 9g's K_cal X_w tan(alpha).</p>
<p>Power balance: P_source = P_loss + der(E_stored), where P_source includes the disc's share through the wedge.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={230,255,230}, fillPattern=FillPattern.Solid),
                   Ellipse(extent={{-86,30},{-36,-30}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-80,22},{-42,-22}}, textString="M", lineColor={0,0,0}),
                   Rectangle(extent={{-36,6},{10,-6}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
                   Polygon(points={{10,-50},{62,-50},{62,50},{10,-50}}, lineColor={0,0,0}, fillColor={120,120,120}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{62,50},{68,-50}}, lineColor={0,0,0}, fillColor={80,80,80}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{70,80},{82,-80}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,90},{60,52}}, textString="EWB", lineColor={0,0,0}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="alpha=%alpha", lineColor={0,0,0})}),
    experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-3));
end EWB;
