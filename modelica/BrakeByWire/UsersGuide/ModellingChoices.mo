within BrakeByWire.UsersGuide;
class ModellingChoices "Modelling choices: readings of the paper's equations"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p>Where the equations of Arasteh and Assadian (2022) cannot be used as printed, the library takes these readings
(the repository's <code>docs/paper-readings.md</code> gives the derivations).</p>
<h4>EHB</h4>
<ul>
<li>Eq 1 takes sqrt(P_in - P_cyl), so the flow cannot reverse. The orifice uses
<code>Q = C_d S u sqrt(2/rho) dp / (dp^2 + dp_smooth^2)^(1/4)</code>, equal to the turbulent law for |dp| much larger than
dp_smooth = 1 kPa and smooth through zero.</li>
<li>The clamp force is <code>K_cal max(x_cal - x_0, 0)</code>, the spring term of Eq 2 (the paper prints no output equation).</li>
<li><code>P_usage</code> is the valve loss of Eqs 25a-25b.</li>
</ul>
<h4>EMB and EWB</h4>
<ul>
<li>Eq 10b takes |omega|: <code>dz/dt = omega - sigma_0 |omega| z / g(omega)</code>.</li>
<li>The static friction level grows with the clamp force by the same G as the Coulomb level (Eq 10d):
<code>tau_s + G F_cl</code>, as in the first author's model.</li>
<li>N_s is read as the screw lead per radian [m/rad] and N_p as the gear reduction [1]; only the product enters.
The L N of Eqs 9b and 9d is the same product.</li>
<li>EWB: the normal force is <code>K_cal max(X_w tan(alpha) - x_0, 0)</code> with x_0 = 0 (Eqs 9e, 9g; Eq 9h mixes X_w and X_cal);
the wedge inertia is <code>m_w (1 + tan^2 alpha)</code>. The pad friction that drags the wedge in is power the disc
delivers, counted as a source (<code>wedge.discPower</code>).</li>
<li>With mu_cal = 0.35 &gt; tan(10 deg), Table 1's initial EWB is open-loop unstable (negative stiffness of Eq 9e).</li>
</ul>
<h4>Numerics</h4>
<ul>
<li>The tyre slip and the disc brake torque are regularized near standstill (v_min, omega_smooth).</li>
<li>Clamp forces use <code>max(., 0)</code>: an event when the pads touch.</li>
</ul></html>"));
end ModellingChoices;
