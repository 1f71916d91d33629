within BrakeByWire.UsersGuide;
class References "References"
  extends BrakeByWire.Icons.Information;
  annotation (Documentation(info="<html>
<ol>
<li>E. Arasteh and F. Assadian: A Comparative Analysis of Brake-by-Wire Smart Actuators Using Optimization Strategies.
<i>Energies</i> 15 (2022) 634, doi:10.3390/en15020634. The equations, Table 1 and the results this library
reproduces (its Figure 2, the bond graphs, was not in the text we had).</li>
<li>J. Zhao, D. Song, B. Zhu, Z. Chen, Y. Sun: Nonlinear Backstepping Control of Electro-Hydraulic Brake System Based on
Bond Graph Model. <i>IEEE Access</i> 8 (2020) 19100-19112. The EHB model the paper follows.</li>
<li>X. Wang, S. Lin, S. Wang: Dynamic Friction Parameter Identification Method with LuGre Model for Direct-Drive Rotary
Torque Motor. <i>Mathematical Problems in Engineering</i> 2016. The friction model of Eq 10.</li>
<li>M. Burckhardt: <i>Fahrwerktechnik: Radschlupf-Regelsysteme</i>. Vogel, W&uuml;rzburg, 1993. The tyre-road friction law
and its coefficients for dry and wet asphalt, snow and ice (<code>Vehicle.Roads</code>), as tabulated in
U. Kiencke, L. Nielsen: <i>Automotive Control Systems</i>. Springer.</li>
<li>F. E. Cellier, A. Nebot: The Modelica Bond Graph Library. <i>Proceedings of the 4th International Modelica
Conference</i>, 2005. The style of the bond-graph elements and their icons.</li>
<li>D. Karnopp, D. Margolis, R. Rosenberg: <i>System Dynamics: Modeling, Simulation, and Control of Mechatronic
Systems</i>. Wiley. Bond-graph conventions.</li>
</ol></html>"));
end References;
