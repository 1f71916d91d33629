within BrakeByWire.Vehicle;
model EMBCorner "EMB braking the one-wheel vehicle: its clamp force presses both pads on the wheel's disc"
  extends BrakeByWire.Actuators.EMB;
  extends BrakeByWire.Vehicle.BaseClasses.PartialCorner;
  BrakeByWire.Vehicle.DiscBrake brake(mu_pad=mu_pad, r_disc=r_disc, omega_smooth=omega_smooth) "Disc brake, both pads: T_b = 2 mu_pad r_disc F_cl"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={0,-160})));
  BrakeByWire.Units.Power P_lossCorner = P_loss + brake.lossPower + car.P_loss "Power dissipated by all dissipative elements of actuator and vehicle";
  BrakeByWire.Units.Energy E_storedCorner = E_stored + car.E_kinetic "Energy held by the actuator's storage elements and the vehicle's motion";
equation
  connect(F_cl, brake.F_cl) annotation (Line(points={{110,35},{120,35},{120,-130},{-20,-130},{-20,-160},{10,-160}}, color={0,0,127}));
  connect(brake.port, car.hub) annotation (Line(points={{0,-150},{0,-180},{30,-180},{30,-160},{40,-160}}, color={0,0,0}));
  annotation (Documentation(info="<html>
<p>The <a href=\"modelica://BrakeByWire.Actuators.EMB\">EMB</a> with the one-wheel vehicle
(<a href=\"modelica://BrakeByWire.Vehicle.BaseClasses.PartialCorner\">PartialCorner</a>): the clamp force modulates the
disc brake, a resistive bond on the wheel's 1-junction (<code>car.hub</code>), whose torque T_b = 2 mu_pad r_disc F_cl
tanh(omega/omega_smooth) takes the wheel's kinetic energy. The actuator's own equations are those of the stand-alone EMB.</p>
<p>Power balance: P_source = P_lossCorner + der(E_storedCorner) (the vehicle's kinetic energy is stored energy);
for the vehicle alone, the kinetic energy lost equals E_brake + E_tyre + E_bearing.</p></html>"),
    Icon(graphics={Ellipse(extent={{40,-20},{100,-80}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid),
                   Text(extent={{-150,-110},{150,-150}}, textString="M=%M", lineColor={0,0,0})}));
end EMBCorner;
