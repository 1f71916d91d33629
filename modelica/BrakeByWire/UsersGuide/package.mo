within BrakeByWire;
package UsersGuide "User's Guide"
  extends BrakeByWire.Icons.Information;
  annotation (DocumentationClass=true, Documentation(info="<html>
<p>The library models the three brake-by-wire actuators of Arasteh and Assadian (Energies 2022, 15, 634)
as bond graphs, with the one-wheel vehicle they brake and the sampled controllers of the closed loops.
Read, in this order:</p>
<ul>
<li><a href=\"modelica://BrakeByWire.UsersGuide.Overview\">Overview</a>: what is in the library and how the parts fit;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.Conventions\">Conventions</a>: bond directions, signs, units, names;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.ModellingChoices\">Modelling choices</a>: where the paper's printed equations need a reading;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">Parameters</a>: where each value comes from;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.References\">References</a>;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.ReleaseNotes\">Release notes</a>;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.Contact\">Contact</a>;</li>
<li><a href=\"modelica://BrakeByWire.UsersGuide.License\">License</a>.</li>
</ul></html>"));
end UsersGuide;
