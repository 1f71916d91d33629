within BrakeByWire;
package Actuators "The three brake-by-wire actuators as bond graphs (the topology of Eqs 1-10)"
  annotation (Documentation(info="<html>
<p>Each actuator is a complete model that compiles to an FMU on its own. Inputs, outputs and
parameters are at the top level, named in the paper's notation; defaults are Table 1's initial set. The
min/max attributes and the initialization checks are the physical ranges; Table 1's bounds are the
optimizer's search box (<a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide.Parameters</a>),
and a value outside them is simulated.</p>
<ul>
<li><a href=\"modelica://BrakeByWire.Actuators.EHB\">EHB</a>: inputs u_b, u_d; outputs F_cl, P_usage, E_usage, P_cyl.</li>
<li><a href=\"modelica://BrakeByWire.Actuators.EMB\">EMB</a> and <a href=\"modelica://BrakeByWire.Actuators.EWB\">EWB</a>:
input V_in; outputs F_cl, P_usage, E_usage, I_m, omega_m.</li>
</ul>
<p>Every actuator also shows its power balance: <code>P_source</code> (power delivered by all sources),
<code>P_loss</code> (sum of all loss powers) and <code>E_stored</code> (energy in all storage elements), with
P_source = P_loss + der(E_stored).</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0}), Text(extent={{-50,30},{50,-30}}, textString="BbW")}));
end Actuators;
