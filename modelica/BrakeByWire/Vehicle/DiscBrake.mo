within BrakeByWire.Vehicle;
model DiscBrake "Disc brake: friction torque from the clamp force (modulated R element on the wheel)"
  extends BrakeByWire.Interfaces.OnePort;
  parameter Real mu_pad(unit="1", min=0) = 0.35 "Pad-to-disc friction coefficient (first author's mu_cal)";
  parameter Real r_disc(unit="m", min=0) = 0.11 "Effective friction radius (estimate, low confidence)";
  parameter Real n_faces(unit="1") = 2 "Number of friction faces (both pads)";
  parameter Real omega_smooth(unit="rad/s", min=0) = 0.1 "Speed below which the torque is regularized (numerical choice)";
  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Clamp force from the actuator"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
  Real omega(unit="rad/s") "Wheel speed (the port flow)";
  Real tau_b(unit="N.m") "Brake torque (the port effort)";
  Real lossPower(unit="W") "Power dissipated in the brake";
equation
  omega = f;
  tau_b = e;
  tau_b = n_faces*mu_pad*r_disc*F_cl*tanh(omega/omega_smooth);
  lossPower = tau_b*omega;
  annotation (Documentation(info="<html><p>tau_b = n_faces mu_pad r_disc F_cl tanh(omega/omega_smooth): Coulomb friction,
regularized near standstill.</p></html>"),
    Icon(graphics={Rectangle(extent={{-20,60},{20,-60}}, lineColor={0,0,0}, fillColor={180,180,180}, fillPattern=FillPattern.Solid)}));
end DiscBrake;
