within BrakeByWire.Vehicle;
model DiscBrake "Disc brake: friction torque from the clamp force (modulated R element on the wheel)"
  extends BrakeByWire.Interfaces.OnePort;
  parameter BrakeByWire.Units.DimensionlessRatio mu_pad(min=0) = 0.35 "Pad-to-disc friction coefficient (first author's mu_cal)";
  parameter BrakeByWire.Units.Length r_disc(min=0) = 0.11 "Effective friction radius (estimate, low confidence)";
  parameter BrakeByWire.Units.DimensionlessRatio n_faces = 2 "Number of friction faces (both pads)";
  parameter BrakeByWire.Units.AngularVelocity omega_smooth(min=0) = 0.1 "Speed below which the torque is regularized (numerical choice)";
  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Clamp force from the actuator"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
  BrakeByWire.Units.AngularVelocity omega "Wheel speed (the port flow)";
  BrakeByWire.Units.Torque tau_b "Brake torque (the port effort)";
  BrakeByWire.Units.Power lossPower "Power dissipated in the brake";
equation
  omega = f;
  tau_b = e;
  tau_b = n_faces*mu_pad*r_disc*F_cl*tanh(omega/omega_smooth);
  lossPower = tau_b*omega;
  annotation (Documentation(info="<html><p>tau_b = n_faces mu_pad r_disc F_cl tanh(omega/omega_smooth): Coulomb friction,
regularized near standstill.</p></html>"),
    Icon(graphics={Rectangle(extent={{-15,40},{15,-40}}, lineColor={0,0,0}, fillColor={180,180,180}, fillPattern=FillPattern.Solid),
                   Text(extent={{-100,-45},{100,-72}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-72},{100,-100}}, textString="r=%r_disc", lineColor={0,0,0})}));
end DiscBrake;
