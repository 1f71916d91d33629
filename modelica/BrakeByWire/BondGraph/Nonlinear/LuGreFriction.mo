within BrakeByWire.BondGraph.Nonlinear;
model LuGreFriction "LuGre friction (Eq 10) on a rotational 1-junction, with load-dependent Coulomb and static levels"
  extends BrakeByWire.Interfaces.OnePort;
  parameter BrakeByWire.Units.RotationalSpringConstant sigma_0(min=0) "Bristle stiffness";
  parameter BrakeByWire.Units.RotationalDampingConstant sigma_1(min=0) "Bristle damping";
  parameter BrakeByWire.Units.RotationalDampingConstant sigma_2(min=0) "Viscous friction coefficient";
  parameter BrakeByWire.Units.AngularVelocity omega_s(min=0) "Stribeck speed";
  parameter BrakeByWire.Units.DimensionlessRatio j(min=0) "Stribeck shape exponent";
  parameter BrakeByWire.Units.Torque C(min=0) "Coulomb friction torque at no load (Eq 10d)";
  parameter BrakeByWire.Units.TorquePerForce G(min=0) "Growth of the Coulomb and static torques with the clamp force (Eq 10d)";
  parameter BrakeByWire.Units.Torque tau_s(min=0) "Static friction torque at no load";
  BrakeByWire.Interfaces.RealInput F_n(unit="N") "Clamp force that loads the gear train"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
  BrakeByWire.Units.AngularVelocity omega "Sliding speed (the port flow)";
  BrakeByWire.Units.Torque tau_f "Friction torque (the port effort)";
  BrakeByWire.Units.Torque tau_c "Coulomb level";
  BrakeByWire.Units.Torque g "Stribeck curve g(omega)";
  BrakeByWire.Units.Angle z(start=0, fixed=true, nominal=1e-4) "Bristle deflection";
  BrakeByWire.Units.AngularVelocity dz "Bristle deflection rate";
  BrakeByWire.Units.Energy energy "Elastic energy stored in the bristles";
  BrakeByWire.Units.Power lossPower "Dissipated power: friction power less the rate of bristle energy";
equation
  omega = f;
  tau_f = e;
  tau_c = C + G*F_n;
  g = tau_c + (tau_s + G*F_n - tau_c)*exp(-abs(omega/omega_s)^j);
  // Eq 10b as printed lacks the absolute value; LuGre has sigma_0*|omega|*z/g (errata).
  dz = omega - sigma_0*abs(omega)*z/g;
  der(z) = dz;
  tau_f = sigma_0*z + sigma_1*dz + sigma_2*omega;
  energy = 0.5*sigma_0*z^2;
  lossPower = tau_f*omega - sigma_0*z*dz;
  annotation (Documentation(info="<html>
<p>Eq 10: g = tau_c + (tau_s(F_n) - tau_c) exp(-|omega/omega_s|^j), dz/dt = omega - sigma_0 |omega| z / g,
tau_f = sigma_0 z + sigma_1 dz/dt + sigma_2 omega, with tau_c = C + G F_n (Eq 10d). The static level grows with
the load by the same G (tau_s(F_n) = tau_s + G F_n), as in the first author's model.</p>
<p>The bristles store <code>energy = sigma_0 z^2 / 2</code>; the rest of the friction power is <code>lossPower</code>.</p></html>"),
    Icon(graphics={Text(extent={{-60,45},{60,-25}}, textString="R", lineColor={0,0,0}),
                   Text(extent={{-60,-20},{60,-42}}, textString="LuGre", lineColor={0,0,0}),
                   Text(extent={{-100,-45},{100,-72}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-72},{100,-100}}, textString="C=%C", lineColor={0,0,0})}));
end LuGreFriction;
