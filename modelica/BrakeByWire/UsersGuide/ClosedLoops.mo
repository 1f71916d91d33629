within BrakeByWire.UsersGuide;
class ClosedLoops "Closed loops: the paper's experiment in a Modelica tool and as FMUs"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p><a href=\"modelica://BrakeByWire.ClosedLoop.EMBClosedLoop\">ClosedLoop.EMBClosedLoop</a>,
<a href=\"modelica://BrakeByWire.ClosedLoop.EWBClosedLoop\">EWBClosedLoop</a> and
<a href=\"modelica://BrakeByWire.ClosedLoop.EHBClosedLoop\">EHBClosedLoop</a> are the paper's closed loops: the actuator,
its controller (Fig. 3 for the motor-driven brakes, Fig. 5 for the EHB) and the force reference. Simulate one as it is
for the 10 kN step of Table 2 with Table 1's initial set (2 s; the experiment annotation sets it); set
<code>rate = 10e3</code> for the 10 kN/s ramp of Table 3, and <code>design</code> to another record of
<a href=\"modelica://BrakeByWire.ClosedLoop.Designs\">ClosedLoop.Designs</a> for another set.</p>
<p>A design record holds the set's physical parameters and the controller coefficients that the repository's
Python design (<code>orchestrator.control</code>: Youla parametrization, then discretization at 20 kHz) computes for
them, padded with zeros to the controller blocks' orders. The records are generated (<code>make records</code>) and
a test holds the committed ones to the design; do not edit them by hand: a new design is a new set in Python.
A record's matrix sizes must be the blocks' orders (current 2, speed 12, force 14; the EHB's force 4).</p>
<p>The controllers sample at 20 kHz. <a href=\"modelica://BrakeByWire.Control.Sampler\">Control.Sampler</a> holds the
reference and the measurements over each sample, so the commands are held too; the loop is then the repository's
compiled loop (<code>orchestrator.loop.fastloop</code>) sample for sample, and <code>make closed-loops</code> shows
the energy, peak power, settling time and overshoot of both for every set.</p>
<p>As FMUs: <code>make fmus</code> builds <code>fmus/EMBClosedLoop.fmu</code>, <code>EWBClosedLoop.fmu</code> and
<code>EHBClosedLoop.fmu</code> (reference and design as parameters), and the controller FMUs
<code>EMBController.fmu</code>, <code>EWBController.fmu</code>, <code>EHBController.fmu</code>
(<a href=\"modelica://BrakeByWire.ClosedLoop.Controllers\">ClosedLoop.Controllers</a>: the initial design as defaults).
<code>make ssp</code> writes the SSP archives and the sets' parameter files; the repository's
<code>docs/using-the-fmus.md</code> says how to run them in FMPy, libcosim and other tools.</p></html>"));
end ClosedLoops;
