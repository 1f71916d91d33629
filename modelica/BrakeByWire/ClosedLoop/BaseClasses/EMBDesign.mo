within BrakeByWire.ClosedLoop.BaseClasses;
record EMBDesign "One EMB design: the physical parameters and the controller designed for them"
  parameter Real L_m(unit="H") "Motor inductance" annotation (Dialog(group="Plant"));
  parameter Real R_m(unit="Ohm") "Motor resistance" annotation (Dialog(group="Plant"));
  parameter Real J_m(unit="kg.m2") "Moment of inertia of motor, gears and screw (Table 1 prints kg m^2 s^-2)" annotation (Dialog(group="Plant"));
  parameter Real D_m(unit="N.m.s/rad") "Viscous friction of the drive train" annotation (Dialog(group="Plant"));
  parameter Real N_s(unit="m/rad") "Screw lead per radian (Table 1 N_s)" annotation (Dialog(group="Plant"));
  parameter Real N_p(unit="1") "Gear reduction (Table 1 N_p)" annotation (Dialog(group="Plant"));
  parameter Real K_cal(unit="N/m") "Caliper stiffness" annotation (Dialog(group="Plant"));
  parameter Real K_t(unit="N.m/A") "Motor torque and back-EMF constant" annotation (Dialog(group="Plant"));
  parameter Real x_0(unit="m") "Caliper clearance" annotation (Dialog(group="Plant"));
  parameter Real sigma_0(unit="N.m/rad") "LuGre bristle stiffness" annotation (Dialog(group="Plant"));
  parameter Real sigma_1(unit="N.m.s/rad") "LuGre bristle damping" annotation (Dialog(group="Plant"));
  parameter Real sigma_2(unit="N.m.s/rad") "LuGre viscous coefficient" annotation (Dialog(group="Plant"));
  parameter Real omega_s(unit="rad/s") "LuGre Stribeck speed" annotation (Dialog(group="Plant"));
  parameter Real j(unit="1") "LuGre Stribeck shape exponent" annotation (Dialog(group="Plant"));
  parameter Real C(unit="N.m") "Coulomb friction torque at no load (Eq 10d)" annotation (Dialog(group="Plant"));
  parameter Real G(unit="N.m/N") "Growth of Coulomb and static torque with clamp force (Eq 10d)" annotation (Dialog(group="Plant"));
  parameter Real tau_s(unit="N.m") "Static friction torque at no load (grows with G F_cl)" annotation (Dialog(group="Plant"));
  parameter Real Ts(unit="s") "Sample period of the controllers (the control rate's inverse)" annotation (Dialog(group="Controller"));
  parameter Real[2, 2] A_current "Current controller: state matrix" annotation (Dialog(group="Controller"));
  parameter Real[2] B_current "Current controller: input matrix (a column)" annotation (Dialog(group="Controller"));
  parameter Real[2] C_current "Current controller: output matrix (a row)" annotation (Dialog(group="Controller"));
  parameter Real D_current(unit="V/A") "Current controller: feed-through" annotation (Dialog(group="Controller"));
  parameter Real[12, 12] A_speed "Speed controller: state matrix" annotation (Dialog(group="Controller"));
  parameter Real[12] B_speed "Speed controller: input matrix (a column)" annotation (Dialog(group="Controller"));
  parameter Real[12] C_speed "Speed controller: output matrix (a row)" annotation (Dialog(group="Controller"));
  parameter Real D_speed(unit="A.s/rad") "Speed controller: feed-through" annotation (Dialog(group="Controller"));
  parameter Real[14, 14] A_force "Force controller: state matrix" annotation (Dialog(group="Controller"));
  parameter Real[14] B_force "Force controller: input matrix (a column)" annotation (Dialog(group="Controller"));
  parameter Real[14] C_force "Force controller: output matrix (a row)" annotation (Dialog(group="Controller"));
  parameter Real D_force(unit="rad/(N.s)") "Force controller: feed-through" annotation (Dialog(group="Controller"));
  parameter Real k_aw_current(unit="A/V") "Current controller: anti-windup gain" annotation (Dialog(group="Controller"));
  parameter Real k_aw_speed(unit="rad/(A.s)") "Speed controller: anti-windup gain" annotation (Dialog(group="Controller"));
  parameter Real V_max(unit="V") "Supply voltage limit" annotation (Dialog(group="Controller"));
  parameter Real I_max(unit="A") "Motor current limit" annotation (Dialog(group="Controller"));
  parameter Real band(unit="N") "Force error over which the friction feed-forward reaches its full value" annotation (Dialog(group="Controller"));
  parameter Real omega_approach(unit="rad/s") "Motor speed that closes the clearance at the approach speed" annotation (Dialog(group="Controller"));
  parameter Real F_contact(unit="N") "Clamp force that counts as first contact" annotation (Dialog(group="Controller"));
  parameter Real approach_on(unit="1") "1: close the clearance first; 0: the actuator has no clearance" annotation (Dialog(group="Controller"));
  parameter Boolean compensate_friction "Add the friction feed-forward current to the speed loop" annotation (Dialog(group="Controller"));
  annotation (Documentation(info="<html><p>The fields of one EMB design: the plant's parameters
(<code>orchestrator.physics.parameters</code>) and the parameters of <code>BrakeByWire.Control.MotorController</code>
(<code>orchestrator.fmi.controllers.controller_values</code>), the matrices padded with zeros to the block's
orders. The sets are the records of <code>ClosedLoop.Designs</code>. Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>); do not edit.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,220}, fillPattern=FillPattern.Solid),
                   Text(extent={{-150,110},{150,70}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-90,40},{90,-40}}, textString="EMB design", lineColor={0,0,0})}));
end EMBDesign;
