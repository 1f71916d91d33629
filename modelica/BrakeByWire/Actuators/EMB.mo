within BrakeByWire.Actuators;
model EMB "Electro-mechanical brake (Eqs 8a-8d with LuGre friction, Eq 10)"
  parameter Real L_m(unit="H", min=4.48e-5, max=5e-3) = 5.6e-5 "Motor inductance (Table 1 initial)";
  parameter Real R_m(unit="Ohm", min=2.5e-2, max=1e-1) = 5e-2 "Motor resistance (Table 1 initial)";
  parameter Real J_m(unit="kg.m2", min=6.0e-5, max=5.8e-4) = 2.9e-4 "Moment of inertia of motor, gears and screw (Table 1 initial; Table 1 prints kg m^2 s^-2)";
  parameter Real D_m(unit="N.m.s/rad", min=2.0e-4, max=1.5e-2) = 9e-3 "Viscous friction of the drive train (Table 1 initial)";
  parameter Real N_s(unit="m/rad", min=7.96e-5, max=1.3e-3) = 6.37e-4 "Screw lead per radian (Table 1 initial N_s; only N_s*N_p enters)";
  parameter Real N_p(unit="1", min=0.022556390977443608, max=0.06766917293233082) = 4.14e-2 "Gear reduction (Table 1 initial N_p, bounds 6/266..18/266; only N_s*N_p enters)";
  parameter Real K_cal(unit="N/m", min=2.3e7, max=4.3e7) = 3.35e7 "Caliper stiffness (Table 1 initial)";
  parameter Real K_t(unit="N.m/A", min=5.0e-2, max=5.2e-1) = 6.97e-2 "Motor torque and back-EMF constant (Table 1 initial)";
  parameter Real x_0(unit="m", min=0) = 0.15e-3 "Caliper clearance (first author's model)";
  parameter Real sigma_0(unit="N.m/rad", min=0) = 1e3 "LuGre bristle stiffness (estimate: bristle mode about 300 Hz)";
  parameter Real sigma_1(unit="N.m.s/rad", min=0) = 1.077 "LuGre bristle damping (estimate: 2 sqrt(sigma_0 J_m) at the initial J_m)";
  parameter Real sigma_2(unit="N.m.s/rad", min=0) = 0 "LuGre viscous coefficient (estimate: D_m carries the viscous friction)";
  parameter Real omega_s(unit="rad/s", min=0) = 0.5 "LuGre Stribeck speed (estimate)";
  parameter Real j(unit="1", min=0) = 2 "LuGre Stribeck shape exponent (estimate: Gaussian)";
  parameter Real C(unit="N.m", min=0) = 0.0304 "Coulomb torque at no load, Eq 10d (first author's model)";
  parameter Real G(unit="N.m/N", min=0) = 1.17e-5 "Coulomb and static torque per clamp force, Eq 10d (first author's model)";
  parameter Real tau_s(unit="N.m", min=0) = 0.0379 "Static friction torque at no load (first author's model)";

  BrakeByWire.Interfaces.RealInput V_in(unit="V") "Motor voltage"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput F_cl(unit="N") "Clamp force"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput P_usage(unit="W") "Electrical power drawn, V_in*I_m"
    annotation (Placement(transformation(extent={{100,20},{120,40}})));
  BrakeByWire.Interfaces.RealOutput E_usage(unit="J", start=0, fixed=true) "Electrical energy drawn, the integral of P_usage"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput I_m(unit="A") "Motor current (measured)"
    annotation (Placement(transformation(extent={{100,-40},{120,-20}})));
  BrakeByWire.Interfaces.RealOutput omega_m(unit="rad/s") "Motor speed (measured)"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));

  BrakeByWire.Actuators.Components.MotorDrive drive(L_m=L_m, R_m=R_m, J_m=J_m, D_m=D_m, N=N_s*N_p, K_t=K_t,
    sigma_0=sigma_0, sigma_1=sigma_1, sigma_2=sigma_2, omega_s=omega_s, j=j, C=C, G=G, tau_s=tau_s)
    "Motor, drive train and screw"
    annotation (Placement(transformation(extent={{-60,-20},{-20,20}})));
  BrakeByWire.BondGraph.Nonlinear.ContactStiffness caliper(k=K_cal, x_0=x_0) "Caliper contact stiffness K_cal with clearance x_0"
    annotation (Placement(transformation(extent={{20,-10},{40,10}})));

  Real P_source(unit="W") = drive.supply.power "Power delivered by all sources";
  Real P_loss(unit="W") = drive.P_loss "Power dissipated by all dissipative elements";
  Real E_stored(unit="J") = drive.E_stored + caliper.energy "Energy held by all storage elements";
equation
  connect(V_in, drive.V_in);
  connect(drive.port_b, caliper.port);
  drive.F_n = F_cl;
  F_cl = caliper.F;
  I_m = drive.I_m;
  omega_m = drive.omega_m;
  P_usage = V_in*I_m;
  der(E_usage) = P_usage;
  annotation (
    Documentation(info="<html>
<p>A DC motor drives the caliper through a planetary gear and a ball screw (Figure 1b, Figure 2b).
States: winding flux L_m I_m, rotor momentum J_m omega_m, LuGre bristle deflection z, caliper travel X_cal, and E_usage.</p>
<p>Defaults are Table 1's initial EMB set, bounds Table 1's; x_0 and the LuGre constants are in the <a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide</a>.</p>
<p>Power balance: P_source = P_loss + der(E_stored).</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={230,240,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,30},{90,-30}}, textString="EMB")}));
end EMB;
