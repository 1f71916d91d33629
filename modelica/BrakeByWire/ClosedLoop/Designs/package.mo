within BrakeByWire.ClosedLoop;
package Designs "One record per actuator and parameter set: the physical parameters and the designed controller coefficients (generated)"
  annotation (Documentation(info="<html>
<p><code>&lt;Actuator&gt;Initial</code>, <code>&lt;Actuator&gt;PaperTF</code> and <code>&lt;Actuator&gt;PaperNL</code> hold
Table 1's three sets; <code>&lt;Actuator&gt;OursTF</code> and <code>&lt;Actuator&gt;OursNL</code> our optimized ones once
<code>make optimize</code> and <code>make records</code> have run. Each is the set's physical parameters with the
cascade that <code>orchestrator.control</code> designs for it, discretized at 20 kHz and padded with zeros to the
controller blocks' orders. Choose one in a closed loop with e.g.
<code>EMBClosedLoop(design=BrakeByWire.ClosedLoop.Designs.EMBPaperTF())</code>.</p>
<p>Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>);
<code>tests/test_closed_loop_models.py</code> regenerates them and checks that the committed records are current.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={255,255,220}, fillPattern=FillPattern.Solid)}));
end Designs;
