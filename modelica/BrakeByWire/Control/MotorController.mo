within BrakeByWire.Control;
block MotorController "EMB and EWB cascade of Fig. 3: force, speed and current loops, friction feed-forward and clearance approach"
  parameter BrakeByWire.Units.Time Ts(min=0) = 5e-5 "Sample period (20 kHz)";
  parameter Integer n_current(min=1) = 2 "Order of the current controller (maximum; padded with zeros)";
  parameter Integer n_speed(min=1) = 12 "Order of the speed controller (maximum; padded with zeros)";
  parameter Integer n_force(min=1) = 14 "Order of the force controller (maximum; padded with zeros)";
  parameter Real[n_current, n_current] A_current = zeros(n_current, n_current) "Current controller: state matrix";
  parameter Real[n_current] B_current = zeros(n_current) "Current controller: input matrix";
  parameter Real[n_current] C_current = zeros(n_current) "Current controller: output matrix";
  parameter Real D_current = 0 "Current controller: feed-through [V/A]";
  parameter Real k_aw_current = 0 "Current controller: anti-windup gain [A/V]";
  parameter Real[n_speed, n_speed] A_speed = zeros(n_speed, n_speed) "Speed controller: state matrix";
  parameter Real[n_speed] B_speed = zeros(n_speed) "Speed controller: input matrix";
  parameter Real[n_speed] C_speed = zeros(n_speed) "Speed controller: output matrix";
  parameter Real D_speed = 0 "Speed controller: feed-through [A.s/rad]";
  parameter Real k_aw_speed = 0 "Speed controller: anti-windup gain [rad/(A.s)]";
  parameter Real[n_force, n_force] A_force = zeros(n_force, n_force) "Force controller: state matrix";
  parameter Real[n_force] B_force = zeros(n_force) "Force controller: input matrix";
  parameter Real[n_force] C_force = zeros(n_force) "Force controller: output matrix";
  parameter Real D_force = 0 "Force controller: feed-through [rad/(N.s)]";
  parameter BrakeByWire.Units.Voltage V_max(min=0) = 42 "Supply voltage limit";
  parameter BrakeByWire.Units.Current I_max(min=0) = 25 "Motor current limit";
  parameter BrakeByWire.Units.AngularVelocity omega_approach = 0 "Motor speed that closes the clearance at the approach speed";
  parameter BrakeByWire.Units.Force F_contact = 1 "Clamp force that counts as first contact";
  parameter BrakeByWire.Units.DimensionlessRatio approach_on = 1 "1: close the clearance first; 0: the actuator has no clearance";
  parameter Boolean compensate_friction = true "Add the friction feed-forward current to the speed loop";
  parameter BrakeByWire.Units.Torque C(min=0) = 0.0304 "Coulomb torque at no load, Eq 10d";
  parameter BrakeByWire.Units.TorquePerForce G(min=0) = 1.17e-5 "Growth of the friction levels with the clamp force, Eq 10d";
  parameter BrakeByWire.Units.Torque tau_s(min=0) = 0.0379 "Static friction torque at no load";
  parameter BrakeByWire.Units.AngularVelocity omega_s(min=0) = 0.5 "Stribeck speed";
  parameter BrakeByWire.Units.DimensionlessRatio j(min=0) = 2 "Stribeck shape exponent";
  parameter BrakeByWire.Units.ElectricalTorqueConstant K_t(min=0) = 0.0697 "Motor torque constant";
  parameter BrakeByWire.Units.Force band(min=0) = 100 "Force error over which the friction feed-forward reaches its full value";
  BrakeByWire.Interfaces.RealInput F_ref(unit="N") "Clamp-force reference"
    annotation (Placement(transformation(extent={{-140,60},{-100,100}})));
  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Measured clamp force"
    annotation (Placement(transformation(extent={{-140,10},{-100,50}})));
  BrakeByWire.Interfaces.RealInput omega_m(unit="rad/s") "Measured motor speed"
    annotation (Placement(transformation(extent={{-140,-50},{-100,-10}})));
  BrakeByWire.Interfaces.RealInput I_m(unit="A") "Measured motor current"
    annotation (Placement(transformation(extent={{-140,-100},{-100,-60}})));
  BrakeByWire.Interfaces.RealOutput V_in(unit="V") "Motor voltage (limited)"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  BrakeByWire.Interfaces.RealOutput omega_ref(unit="rad/s") "Speed reference"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput I_ref(unit="A") "Current reference (limited)"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Control.SampledStateSpace force(n=n_force, Ts=Ts, A=A_force, B=B_force, C=C_force, D=D_force, k_aw=0)
    "Force controller (no limit)"
    annotation (Placement(transformation(extent={{-68,72},{-52,88}})));
  BrakeByWire.Control.SampledStateSpace speed(n=n_speed, Ts=Ts, A=A_speed, B=B_speed, C=C_speed, D=D_speed,
    k_aw=k_aw_speed) "Speed controller"
    annotation (Placement(transformation(extent={{22,72},{38,88}})));
  BrakeByWire.Control.SampledStateSpace current(n=n_current, Ts=Ts, A=A_current, B=B_current, C=C_current,
    D=D_current, k_aw=k_aw_current) "Current controller"
    annotation (Placement(transformation(extent={{22,-68},{38,-52}})));
  BrakeByWire.Control.Limiter currentLimit(lower=-I_max, upper=I_max) "Current limit on the speed controller's output"
    annotation (Placement(transformation(extent={{52,72},{68,88}})));
  BrakeByWire.Control.Limiter voltageLimit(lower=-V_max, upper=V_max) "Voltage limit on the current controller's output"
    annotation (Placement(transformation(extent={{52,-68},{68,-52}})));
  BrakeByWire.Control.FrictionFeedforward friction(C=C, G=G, tau_s=tau_s, omega_s=omega_s, j=j, K_t=K_t, band=band)
    "Friction feed-forward current"
    annotation (Placement(transformation(extent={{-38,12},{-22,28}})));
  BrakeByWire.Control.ClearanceApproach approach(Ts=Ts, F_contact=F_contact, enabled=approach_on) "Clearance approach at a fixed pad speed"
    annotation (Placement(transformation(extent={{-93,42},{-77,58}})));
  BrakeByWire.Blocks.Feedback forceError "Force error F_ref - F_cl"
    annotation (Placement(transformation(extent={{-93,72},{-77,88}})));
  BrakeByWire.Blocks.Feedback speedError "Speed error omega_ref - omega_m"
    annotation (Placement(transformation(extent={{-8,72},{8,88}})));
  BrakeByWire.Blocks.Feedback currentError "Current error I_ref - I_m"
    annotation (Placement(transformation(extent={{-8,-68},{8,-52}})));
  BrakeByWire.Blocks.Switch speedReference "The approach speed while the clearance closes, the force controller's output after"
    annotation (Placement(transformation(extent={{-38,72},{-22,88}})));
  BrakeByWire.Blocks.Constant approachSpeed(k=omega_approach) "Motor speed of the clearance approach"
    annotation (Placement(transformation(extent={{-63,92},{-47,108}})));
  BrakeByWire.Blocks.Gain frictionOn(k=if compensate_friction then 1 else 0) "Friction feed-forward switched on or off"
    annotation (Placement(transformation(extent={{-8,12},{8,28}})));
  BrakeByWire.Blocks.Constant noFeedforward(k=0) "No feed-forward into the force controller"
    annotation (Placement(transformation(extent={{-98,92},{-82,108}})));
  BrakeByWire.Blocks.Constant noCurrentFeedforward(k=0) "No feed-forward into the current controller"
    annotation (Placement(transformation(extent={{-8,-33},{8,-17}})));
  BrakeByWire.Blocks.BooleanConstant running(k=false) "The speed and current controllers are never held"
    annotation (Placement(transformation(extent={{37,27},{53,43}})));
equation
  assert(V_max > 0, "MotorController: the voltage limit V_max must be positive");
  assert(I_max > 0, "MotorController: the current limit I_max must be positive");
  connect(F_ref, forceError.u1) annotation (Line(points={{-120,80},{-94.6,80}}, color={0,0,127}));
  connect(F_cl, forceError.u2) annotation (Line(points={{-120,30},{-100,30},{-100,66},{-85,66},{-85,70.4}}, color={0,0,127}));
  connect(forceError.y, force.e) annotation (Line(points={{-76.2,80},{-69.6,80}}, color={0,0,127}));
  connect(noFeedforward.y, force.u_ff) annotation (Line(points={{-81.2,100},{-75.4,100},{-75.4,84.8},{-69.6,84.8}}, color={0,0,127}));
  connect(force.u, force.u_sat) annotation (Line(points={{-51.2,80},{-48,80},{-48,68},{-60,68},{-60,70.4}}, color={0,0,127}));
  connect(F_ref, approach.F_ref) annotation (Line(points={{-120,80},{-107.3,80},{-107.3,54.8},{-94.6,54.8}}, color={0,0,127}));
  connect(F_cl, approach.F_cl) annotation (Line(points={{-120,30},{-107.3,30},{-107.3,45.2},{-94.6,45.2}}, color={0,0,127}));
  connect(approach.active, force.hold) annotation (Line(points={{-76.2,50},{-71,50},{-71,75.2},{-69.6,75.2}}, color={255,0,255}));
  connect(approachSpeed.y, speedReference.u1) annotation (Line(points={{-46.2,100},{-42.9,100},{-42.9,84.8},{-39.6,84.8}}, color={0,0,127}));
  connect(approach.active, speedReference.u2) annotation (Line(points={{-76.2,50},{-71,50},{-71,64},{-44,64},{-44,80},{-39.6,80}}, color={255,0,255}));
  connect(force.u, speedReference.u3) annotation (Line(points={{-51.2,80},{-45.4,80},{-45.4,75.2},{-39.6,75.2}}, color={0,0,127}));
  connect(speedReference.y, omega_ref) annotation (Line(points={{-21.2,80},{-15,80},{-15,45},{95,45},{95,0},{110,0}}, color={0,0,127}));
  connect(speedReference.y, speedError.u1) annotation (Line(points={{-21.2,80},{-9.6,80}}, color={0,0,127}));
  connect(omega_m, speedError.u2) annotation (Line(points={{-120,-30},{-12,-30},{-12,66},{0,66},{0,70.4}}, color={0,0,127}));
  connect(speedError.y, speed.e) annotation (Line(points={{8.8,80},{20.4,80}}, color={0,0,127}));
  connect(forceError.y, friction.e_F) annotation (Line(points={{-76.2,80},{-74,80},{-74,30},{-45,30},{-45,24.8},{-39.6,24.8}}, color={0,0,127}));
  connect(F_cl, friction.F_cl) annotation (Line(points={{-120,30},{-79.8,30},{-79.8,20},{-39.6,20}}, color={0,0,127}));
  connect(omega_m, friction.omega) annotation (Line(points={{-120,-30},{-79.8,-30},{-79.8,15.2},{-39.6,15.2}}, color={0,0,127}));
  connect(friction.I_ff, frictionOn.u) annotation (Line(points={{-21.2,20},{-9.6,20}}, color={0,0,127}));
  connect(frictionOn.y, speed.u_ff) annotation (Line(points={{8.8,20},{14.6,20},{14.6,84.8},{20.4,84.8}}, color={0,0,127}));
  connect(running.y, speed.hold) annotation (Line(points={{53.8,35},{56,35},{56,66},{17,66},{17,75.2},{20.4,75.2}}, color={255,0,255}));
  connect(speed.u, currentLimit.u) annotation (Line(points={{38.8,80},{50.4,80}}, color={0,0,127}));
  connect(currentLimit.y, speed.u_sat) annotation (Line(points={{68.8,80},{72,80},{72,68},{30,68},{30,70.4}}, color={0,0,127}));
  connect(currentLimit.y, I_ref) annotation (Line(points={{68.8,80},{72,80},{72,60},{110,60}}, color={0,0,127}));
  connect(currentLimit.y, currentError.u1) annotation (Line(points={{68.8,80},{72,80},{72,-35},{-15,-35},{-15,-60},{-9.6,-60}}, color={0,0,127}));
  connect(I_m, currentError.u2) annotation (Line(points={{-120,-80},{0,-80},{0,-69.6}}, color={0,0,127}));
  connect(currentError.y, current.e) annotation (Line(points={{8.8,-60},{20.4,-60}}, color={0,0,127}));
  connect(noCurrentFeedforward.y, current.u_ff) annotation (Line(points={{8.8,-25},{14.6,-25},{14.6,-55.2},{20.4,-55.2}}, color={0,0,127}));
  connect(running.y, current.hold) annotation (Line(points={{53.8,35},{56,35},{56,-20},{17,-20},{17,-64.8},{20.4,-64.8}}, color={255,0,255}));
  connect(current.u, voltageLimit.u) annotation (Line(points={{38.8,-60},{50.4,-60}}, color={0,0,127}));
  connect(voltageLimit.y, current.u_sat) annotation (Line(points={{68.8,-60},{76,-60},{76,-74},{30,-74},{30,-69.6}}, color={0,0,127}));
  connect(voltageLimit.y, V_in) annotation (Line(points={{68.8,-60},{110,-60}}, color={0,0,127}));
  annotation (Documentation(info="<html>
<p><code>orchestrator.control.steps.motor_step</code> as a block: while the clearance approach is active the
speed reference is <code>omega_approach</code> and the force controller is held at zero; otherwise it is the
force controller's output. The speed controller adds the friction feed-forward and is limited to
<code>+/-I_max</code>; the current controller is limited to <code>+/-V_max</code>; both feed their excess back
through their anti-windup gains. The matrices are those of
<code>orchestrator.control.discrete.sampled_controllers</code>, padded with zeros to the orders here.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="F-w-I"),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="Ts=%Ts", lineColor={0,0,0})}));
end MotorController;
