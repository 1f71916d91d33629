within BrakeByWire.UsersGuide;
class Overview "Overview of the library"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<p>The library needs no other library (not even the Modelica Standard Library). Its packages:</p>
<ul>
<li><a href=\"modelica://BrakeByWire.Units\">Units</a>: the physical types (SI) of parameters and variables.</li>
<li><a href=\"modelica://BrakeByWire.Interfaces\">Interfaces</a>: the bond-graph power port (effort, flow) and the signal connectors.</li>
<li><a href=\"modelica://BrakeByWire.BondGraph\">BondGraph</a>: 0- and 1-junctions with any number of bonds,
the sources Se, Sf, MSe, MSf, the elements R, C, I, TF, MTF, GY and the nonlinear elements of the actuators
(turbulent orifice, one-sided contact stiffness, LuGre friction, self-reinforcing wedge), after Cellier's BondLib.</li>
<li><a href=\"modelica://BrakeByWire.Actuators\">Actuators</a>: EHB (Eqs 1-4), EMB (Eqs 8, 10) and EWB (Eqs 9, 10),
each a bond graph with the topology of Eqs 1-10, laid out by us (the paper's Figure 2 was not in the text we
had), and compilable to an FMU on its own.</li>
<li><a href=\"modelica://BrakeByWire.Vehicle\">Vehicle</a>: the one-wheel vehicle with a Burckhardt tyre and a disc brake.</li>
<li><a href=\"modelica://BrakeByWire.Control\">Control</a>: the sampled (20 kHz) controllers of the closed loops and the force reference.</li>
<li><a href=\"modelica://BrakeByWire.Blocks\">Blocks</a>: the few signal blocks the examples and controllers need.</li>
<li><a href=\"modelica://BrakeByWire.Examples\">Examples</a>: open-loop experiments and a braking manoeuvre.</li>
</ul>
<p>The diagrams of the three actuators, as <code>make diagrams</code> draws them from their annotations
(every class's Icon and Diagram are in <code>Resources/Images</code>):</p>
<p><img src=\"modelica://BrakeByWire/Resources/Images/Actuators.EHB.diagram.svg\" alt=\"EHB bond graph\"/></p>
<p><img src=\"modelica://BrakeByWire/Resources/Images/Actuators.EMB.diagram.svg\" alt=\"EMB diagram\"/>
<img src=\"modelica://BrakeByWire/Resources/Images/Actuators.Components.MotorDrive.diagram.svg\" alt=\"motor drive bond graph\"/></p>
<p><img src=\"modelica://BrakeByWire/Resources/Images/Actuators.EWB.diagram.svg\" alt=\"EWB bond graph\"/></p>
<p>The repository's Modelica compiler (<code>modelica_compiler</code>, a Python package of its own) compiles the
actuators, controllers and vehicle corners to FMI 2.0 FMUs (<code>make fmus</code>, whose targets are in
<code>orchestrator/fmi/build.py</code>). The Python package <code>orchestrator</code> runs the closed loops and the
optimizations of the paper, in layers: <code>physics</code> (parameters, the paper's tables, scenarios and a Python
model of the same equations that checks the Modelica models), <code>control</code> (the Youla designs),
<code>fmi</code> (the FMUs), <code>loop</code> (the closed loops), <code>studies</code> (the optimizations and the
vehicle stops) and <code>bench</code>.</p></html>"));
end Overview;
