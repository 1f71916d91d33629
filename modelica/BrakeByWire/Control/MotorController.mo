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
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput omega_ref(unit="rad/s") "Speed reference"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput I_ref(unit="A") "Current reference (limited)"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  BrakeByWire.Control.SampledStateSpace force(n=n_force, Ts=Ts, A=A_force, B=B_force, C=C_force, D=D_force, k_aw=0)
    "Force controller (no limit)";
  BrakeByWire.Control.SampledStateSpace speed(n=n_speed, Ts=Ts, A=A_speed, B=B_speed, C=C_speed, D=D_speed,
    k_aw=k_aw_speed) "Speed controller";
  BrakeByWire.Control.SampledStateSpace current(n=n_current, Ts=Ts, A=A_current, B=B_current, C=C_current,
    D=D_current, k_aw=k_aw_current) "Current controller";
  BrakeByWire.Control.Limiter currentLimit(lower=-I_max, upper=I_max) "Current limit on the speed controller's output";
  BrakeByWire.Control.Limiter voltageLimit(lower=-V_max, upper=V_max) "Voltage limit on the current controller's output";
  BrakeByWire.Control.FrictionFeedforward friction(C=C, G=G, tau_s=tau_s, omega_s=omega_s, j=j, K_t=K_t, band=band)
    "Friction feed-forward current";
  BrakeByWire.Control.ClearanceApproach approach(Ts=Ts, F_contact=F_contact, enabled=approach_on) "Clearance approach at a fixed pad speed";
  BrakeByWire.Blocks.Feedback forceError "Force error F_ref - F_cl";
  BrakeByWire.Blocks.Feedback speedError "Speed error omega_ref - omega_m";
  BrakeByWire.Blocks.Feedback currentError "Current error I_ref - I_m";
  BrakeByWire.Blocks.Switch speedReference "The approach speed while the clearance closes, the force controller's output after";
  BrakeByWire.Blocks.Constant approachSpeed(k=omega_approach) "Motor speed of the clearance approach";
  BrakeByWire.Blocks.Gain frictionOn(k=if compensate_friction then 1 else 0) "Friction feed-forward switched on or off";
  BrakeByWire.Blocks.Constant noFeedforward(k=0) "No feed-forward into the force and current controllers";
  BrakeByWire.Blocks.BooleanConstant running(k=false) "The speed and current controllers are never held";
equation
  assert(V_max > 0, "MotorController: the voltage limit V_max must be positive");
  assert(I_max > 0, "MotorController: the current limit I_max must be positive");
  connect(F_ref, forceError.u1);
  connect(F_cl, forceError.u2);
  connect(forceError.y, force.e);
  connect(noFeedforward.y, force.u_ff);
  connect(force.u, force.u_sat);
  connect(F_ref, approach.F_ref);
  connect(F_cl, approach.F_cl);
  connect(approach.active, force.hold);
  connect(approachSpeed.y, speedReference.u1);
  connect(approach.active, speedReference.u2);
  connect(force.u, speedReference.u3);
  connect(speedReference.y, omega_ref);
  connect(speedReference.y, speedError.u1);
  connect(omega_m, speedError.u2);
  connect(speedError.y, speed.e);
  connect(forceError.y, friction.e_F);
  connect(F_cl, friction.F_cl);
  connect(omega_m, friction.omega);
  connect(friction.I_ff, frictionOn.u);
  connect(frictionOn.y, speed.u_ff);
  connect(running.y, speed.hold);
  connect(speed.u, currentLimit.u);
  connect(currentLimit.y, speed.u_sat);
  connect(currentLimit.y, I_ref);
  connect(currentLimit.y, currentError.u1);
  connect(I_m, currentError.u2);
  connect(currentError.y, current.e);
  connect(noFeedforward.y, current.u_ff);
  connect(running.y, current.hold);
  connect(current.u, voltageLimit.u);
  connect(voltageLimit.y, current.u_sat);
  connect(voltageLimit.y, V_in);
  annotation (Documentation(info="<html>
<p><code>orchestrator.closed_loop._motor_step</code> as a block: while the clearance approach is active the
speed reference is <code>omega_approach</code> and the force controller is held at zero; otherwise it is the
force controller's output. The speed controller adds the friction feed-forward and is limited to
<code>+/-I_max</code>; the current controller is limited to <code>+/-V_max</code>; both feed their excess back
through their anti-windup gains. The matrices are those of
<code>orchestrator.control.discrete.sampled_controllers</code>, padded with zeros to the orders here.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="F-w-I")}));
end MotorController;
