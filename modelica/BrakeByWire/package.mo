within ;
package BrakeByWire "Bond-graph models of brake-by-wire actuators (EHB, EMB, EWB) after Arasteh and Assadian, Energies 15 (2022) 634"
  annotation (
    version="0.2.0",
    versionDate="2026-12-22",
    Documentation(info="<html>
<p>Self-contained Modelica library (no dependency on the Modelica Standard Library) of the brake-by-wire
actuators of Arasteh and Assadian as bond graphs. Its subpackages, in the order of the package browser:</p>
<ul>
<li><a href=\"modelica://BrakeByWire.UsersGuide\">UsersGuide</a>: overview, conventions, modelling choices, the origin
of every parameter, references, release notes, contact and licence;</li>
<li><a href=\"modelica://BrakeByWire.Units\">Units</a>: the SI types of every parameter and variable (after the MSL's);</li>
<li><a href=\"modelica://BrakeByWire.Interfaces\">Interfaces</a>: the power port (effort, flow), the Real and Boolean
signal connectors and the partial one- and two-port elements;</li>
<li><a href=\"modelica://BrakeByWire.BondGraph\">BondGraph</a>: 0- and 1-junctions with any number of bonds, sources,
R, C, I, TF, MTF, GY, the effort and flow detectors and the nonlinear elements the actuators need;</li>
<li><a href=\"modelica://BrakeByWire.Blocks\">Blocks</a>: the signal blocks of the examples and controllers;</li>
<li><a href=\"modelica://BrakeByWire.Control\">Control</a>: the sampled controllers of the closed loops and the
reference source;</li>
<li><a href=\"modelica://BrakeByWire.Actuators\">Actuators</a>: the electro-hydraulic (EHB, Eqs 1-4),
electro-mechanical (EMB, Eqs 8 and 10) and electronic wedge (EWB, Eqs 9 and 10) brake actuators,
each composed from bond-graph elements and compilable to an FMU on its own;</li>
<li><a href=\"modelica://BrakeByWire.Vehicle\">Vehicle</a>: the one-wheel vehicle, the road presets and each actuator
braking it (the corners);</li>
<li><a href=\"modelica://BrakeByWire.Examples\">Examples</a>: open-loop tests with experiment annotations;</li>
<li><a href=\"modelica://BrakeByWire.Icons\">Icons</a>: the icons the packages and the User's Guide extend.</li>
</ul>
<p>Sign convention: a port's flow is positive into the element, so e*f is the power the element takes in.
Every dissipative element has a <code>lossPower</code> [W]; every storage element an <code>energy</code> [J].</p>
<p>Parameter defaults are Table 1's initial set; constants the paper leaves out come from
docs/parameters.md of the repository and the <a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide</a> (the origin is in each parameter's description). The Python package
<code>orchestrator.physics.parameters</code> holds the same values, and a test checks that the two agree.</p>
</html>", revisions="<html>
<ul>
<li>0.2.0, 2026-12-22: the vehicle corners and road presets; Dialog groups and tabs; UsersGuide.Contact and
UsersGuide.License; one version for the library, the Python package and the FMUs.</li>
<li>0.1.0, 2026-12-15: the bond-graph elements, the three actuators, the one-wheel vehicle, the sampled
controllers, the examples, the User's Guide, units and parameter checks.</li>
</ul>
<p>The full history is CHANGELOG.md of the repository and the
<a href=\"modelica://BrakeByWire.UsersGuide.ReleaseNotes\">release notes</a>.</p>
</html>"),
    Icon(graphics={Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="BbW", lineColor={0,0,127})}));
end BrakeByWire;
