within BrakeByWire.UsersGuide;
class VehicleCorners "Vehicle corners: each actuator braking the one-wheel vehicle"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p><a href=\"modelica://BrakeByWire.Vehicle.EHBCorner\">Vehicle.EHBCorner</a>,
<a href=\"modelica://BrakeByWire.Vehicle.EMBCorner\">EMBCorner</a> and
<a href=\"modelica://BrakeByWire.Vehicle.EWBCorner\">EWBCorner</a> put the one-wheel vehicle (which the paper's bond graphs also carry) into
each actuator's bond graph. Each extends its actuator (same parameters, input and outputs, same equations) and
<a href=\"modelica://BrakeByWire.Vehicle.BaseClasses.PartialCorner\">PartialCorner</a>, which adds the
<a href=\"modelica://BrakeByWire.Vehicle.QuarterCar\">QuarterCar</a> (wheel inertia, bearing, Burckhardt tyre, quarter-car
mass), the vehicle's parameters and the outputs v, omega, slip, x, T_b, E_brake, E_tyre. The quarter car starts at
v_start (100 km/h by default) with the wheel rolling; v_start below zero stops the initialization.</p>
<h4>From clamp force to brake torque</h4>
<ul>
<li>EHB and EMB: the clamp force modulates a resistive bond on the wheel's 1-junction (the
<a href=\"modelica://BrakeByWire.Vehicle.DiscBrake\">DiscBrake</a>, both pads):
<code>T_b = 2 mu_pad r_disc F_cl tanh(omega/omega_smooth)</code>. The normal force does no work; the friction takes the
wheel's kinetic energy.</li>
<li>EWB: the wedge's pad friction is a power bond between the disc and the wedge's travel
(<a href=\"modelica://BrakeByWire.Vehicle.WedgePad\">WedgePad</a>): <code>F_B = mu_cal F_N tanh(v_slide/(r_disc omega_smooth))</code>
with the disc's sliding speed past the pad <code>v_slide = r_disc omega - V_w</code>. Forward it drags the wedge in
(self-reinforcement, F_B = mu_cal F_N as in the stand-alone EWB); at rest it vanishes (it only resists the wedge's own
travel); in reverse it pulls the wedge out. The inherited wedge keeps the incline with its own friction off
(<code>wedge.mu_cal = 0</code>); the reaction pad brakes the disc with mu_pad. The stand-alone
<a href=\"modelica://BrakeByWire.Actuators.EWB\">Actuators.EWB</a> is unchanged: its disc slides forward at all times.</li>
</ul>
<h4>Energy</h4>
<p>Kinetic energy lost = E_brake + E_tyre + E_bearing (brake work, contact-patch slip, bearing). The corner as a whole
keeps the power balance <code>P_source = P_lossCorner + der(E_storedCorner)</code>, the vehicle's motion counted as stored
energy.</p>
<h4>Roads</h4>
<p>c1, c2, c3 of the Burckhardt law; the presets of <a href=\"modelica://BrakeByWire.Vehicle.Roads\">Vehicle.Roads</a>
(dry and wet asphalt, snow, ice: Burckhardt 1993, as tabulated by Kiencke and Nielsen) are records, used as in
<a href=\"modelica://BrakeByWire.Examples.EWBCornerOnWetAsphalt\">Examples.EWBCornerOnWetAsphalt</a>. The repository's
<code>orchestrator.physics.roads</code> is their definition and <code>orchestrator.physics.corner</code> the Python reference
of the corners; the FMUs <code>fmus/EHBCorner.fmu</code>, <code>EMBCorner.fmu</code>, <code>EWBCorner.fmu</code> are built by
<code>make fmus</code>.</p></html>"));
end VehicleCorners;
