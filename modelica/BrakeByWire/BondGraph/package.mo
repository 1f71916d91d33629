within BrakeByWire;
package BondGraph "Bond-graph elements: junctions, sources, storage, dissipation, transformers and gyrators"
  annotation (Documentation(info="<html>
<p>Elements in the style of BondLib (Cellier): each element has power ports
(<a href=\"modelica://BrakeByWire.Interfaces.PowerPort\">PowerPort</a>) whose flow is positive into the element.
A connection between two ports is a bond. Junctions take any number of bonds.</p>
<ul>
<li>Junctions: J0 (common effort, flows sum to zero) and J1 (common flow, efforts sum to zero);</li>
<li>Sources: Se, Sf and the modulated MSe, MSf;</li>
<li>Elements: R, C, I, TF, MTF, GY;</li>
<li>Nonlinear: turbulent orifice, one-sided contact stiffness, LuGre friction, wedge.</li>
</ul>
<p>Dissipative elements expose <code>lossPower</code> [W], storage elements <code>energy</code> [J],
sources <code>power</code> [W] (power delivered into the bond graph).</p></html>"),
    Icon(graphics={Line(points={{-80,0},{80,0}}, color={0,0,0}), Line(points={{40,0},{80,30}}, color={0,0,0})}));
end BondGraph;
