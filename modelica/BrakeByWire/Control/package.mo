within BrakeByWire;
package Control "Sampled controllers of the closed loops: state space, limiter, cascade and EHB logic; the reference source"
  annotation (Documentation(info="<html>
<p>The controllers of <code>orchestrator.control</code> as Modelica blocks, sampled at the control
rate (20 kHz). Their matrices are parameters, so one compiled controller serves every parameter set:
the orders are fixed maxima (current 2, speed 12, force 14, EHB 4) and a lower-order design is padded
with zeros, which leaves its input-output behaviour exactly unchanged.</p>
<p>Timing (what a co-simulation master sees): a discrete state <code>x</code> changes only at the sample
instants <code>t_k = k Ts</code>, k = 1, 2, ... Its update at <code>t_k</code> uses the left limits
(<code>pre</code>) of the inputs and of the algebraic signals, which in Co-Simulation are the inputs held
over the step <code>[t_(k-1), t_k)</code>. The outputs <code>u = C x + D e</code> are algebraic, so once the
master sets the new inputs at <code>t_k</code> they are current: the sequence is exactly
<code>u_k = C x_k + D e_k</code>, <code>x_(k+1) = A x_k + B (e_k + k_aw (u_sat,k - u_k))</code>.</p>
<p><code>ForceReference</code> is the scenarios' F_ref (step or ramp) as a block, the signal source of the
closed loops exported as SSP (<code>orchestrator.fmi.ssp</code>).</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,127}), Text(extent={{-50,40},{50,-40}}, textString="z")}));
end Control;
