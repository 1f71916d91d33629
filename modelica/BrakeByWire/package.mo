within ;
package BrakeByWire "Bond-graph models of brake-by-wire actuators (EHB, EMB, EWB) after Arasteh and Assadian, Energies 15 (2022) 634"
  annotation (
    version="0.2.0",
    Documentation(info="<html>
<p>Self-contained Modelica library (no dependency on the Modelica Standard Library) with:</p>
<ul>
<li><a href=\"modelica://BrakeByWire.BondGraph\">BondGraph</a>: a power port with effort and flow,
0- and 1-junctions, sources, R, C, I, TF, GY and the nonlinear elements the actuators need;</li>
<li><a href=\"modelica://BrakeByWire.Actuators\">Actuators</a>: the electro-hydraulic (EHB, Eqs 1-4),
electro-mechanical (EMB, Eqs 8 and 10) and electronic wedge (EWB, Eqs 9 and 10) brake actuators,
each composed from bond-graph elements and compilable to an FMU on its own;</li>
<li><a href=\"modelica://BrakeByWire.Vehicle\">Vehicle</a>: the one-wheel vehicle of the paper's bond graphs;</li>
<li><a href=\"modelica://BrakeByWire.Examples\">Examples</a>: open-loop tests with experiment annotations.</li>
</ul>
<p>Sign convention: a port's flow is positive into the element, so e*f is the power the element takes in.
Every dissipative element has a <code>lossPower</code> [W]; every storage element an <code>energy</code> [J].</p>
<p>Parameter defaults are Table 1's initial set; constants the paper leaves out come from
docs/parameters.md of the repository and the <a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide</a> (the origin is in each parameter's description). The Python package
<code>orchestrator.physics.parameters</code> holds the same values, and a test checks that the two agree.</p>
</html>"),
    Icon(graphics={Rectangle(extent={{-100,-100},{100,100}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="BbW", lineColor={0,0,127})}));
end BrakeByWire;
