within BrakeByWire.UsersGuide;
class Conventions "Conventions: bonds, signs, units, names"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<h4>Bonds and signs</h4>
<ul>
<li>A <a href=\"modelica://BrakeByWire.Interfaces.PowerPort\">PowerPort</a> carries an effort <code>e</code> and a flow
<code>f</code>; the flow is positive <b>into</b> the element, so <code>e*f</code> is the power the element takes in.
A connection of two ports is a bond.</li>
<li>The half-arrow of a bond (the direction of positive power) is given by the junction port it meets:
a <a href=\"modelica://BrakeByWire.BondGraph.Junctions.J1\">J1</a> has <code>portsIn</code> (power into the junction) and
<code>portsOut</code> (power out of it); a <a href=\"modelica://BrakeByWire.BondGraph.Junctions.J0\">J0</a> takes every bond with
its flow positive into the junction.</li>
<li>Sources report <code>power</code>, the power they deliver into the graph; dissipative elements <code>lossPower</code>;
storage elements <code>energy</code>. Every actuator has <code>P_source = P_loss + der(E_stored)</code>.</li>
<li>Efforts are voltage [V], torque [N.m], force [N] or pressure [Pa]; flows current [A], angular velocity [rad/s],
velocity [m/s] or volume flow [m3/s]. The domain belongs to the element, not to the connector, as in BondLib.</li>
</ul>
<h4>Units and parameters</h4>
<ul>
<li>SI units throughout, declared with the types of <a href=\"modelica://BrakeByWire.Units\">Units</a>; angles in rad
(displayed in deg).</li>
<li>Every actuator parameter is checked when the model initializes (an <code>assert</code>, as in the MSL):
physical quantities must be positive (or not negative, for clearances, damping and friction), the wedge angle
lies in (0, pi/2) and the discharge coefficient in (0, 1]. Table 1's bounds are the paper's search box, not a
limit of the model: a value outside them is simulated (the Python <code>simulate</code> warns, naming the bound). A violated check stops the simulation with a message naming the parameter.</li>
<li>The generic elements of <code>BondGraph.Elements</code> are domain-neutral and carry no unit; the actuators bind them
to parameters with units.</li>
</ul>
<h4>Diagrams</h4>
<p>Sources on the left, junctions in the middle with their storage (I, C) and dissipative (R) elements above and
below them, outputs on the right, with the topology of the paper's Eqs 1-10. The layout is ours: the paper's Figure 2, which draws these bond
graphs with the one-wheel vehicle attached, was not in the text we had, so the diagrams are not a copy of it. Signal wires are blue, bonds black.</p></html>"));
end Conventions;
