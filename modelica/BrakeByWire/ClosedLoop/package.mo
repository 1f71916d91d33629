within BrakeByWire;
package ClosedLoop "The paper's closed loops: each actuator under its designed cascade, following the 10 kN step or the 10 kN/s ramp"
  annotation (Documentation(info="<html>
<p><code>EMBClosedLoop</code>, <code>EWBClosedLoop</code> and <code>EHBClosedLoop</code> are the experiment of the paper
(Figures 8-13, Tables 2-3): the actuator of <code>Actuators</code>, its controller of <code>Control</code> with the
coefficients <code>orchestrator.control</code> designs, and the force reference, in one model that a Modelica tool
runs for 2 s without set-up. The reference is a parameter: <code>rate = 0</code> is the step to
<code>F_target</code> at t = 0, <code>rate = 10e3</code> the paper's ramp. The parameter set is the record
<code>design</code>, one of <code>Designs</code> (Table 1's initial set by default).</p>
<p>The controllers sample at 20 kHz; <code>Control.Sampler</code> holds the measurements and the reference over each
sample period, as the Python and C loops and a co-simulation master do, so the models compute the sequence of
<code>orchestrator.loop.fastloop</code>; <code>tests/test_closed_loop_models.py</code> holds them to it
(energy, peak power, settling time and overshoot).</p>
<p><code>Controllers</code> are the controller blocks with each actuator's initial design as defaults (the controller
FMUs of <code>make fmus</code>). <code>BaseClasses</code>, <code>Designs</code> and <code>Controllers</code> are
written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>).</p></html>"),
    Icon(graphics={Rectangle(extent={{-80,40},{-20,-40}}, lineColor={0,0,127}), Rectangle(extent={{20,40},{80,-40}}, lineColor={0,0,0}),
                   Line(points={{-20,0},{20,0}}, color={0,0,127}), Line(points={{50,-40},{50,-70},{-50,-70},{-50,-40}}, color={0,0,127})}));
end ClosedLoop;
