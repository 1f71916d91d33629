within BrakeByWire.Vehicle;
package Roads "Road surfaces: Burckhardt's tyre-road friction coefficients (Burckhardt 1993, as tabulated by Kiencke and Nielsen)"
  constant BrakeByWire.Vehicle.Roads.Burckhardt dryAsphalt = BrakeByWire.Vehicle.Roads.Burckhardt(c1=1.2801, c2=23.99, c3=0.52)
    "Dry asphalt (Burckhardt 1993)";
  constant BrakeByWire.Vehicle.Roads.Burckhardt wetAsphalt = BrakeByWire.Vehicle.Roads.Burckhardt(c1=0.857, c2=33.822, c3=0.347)
    "Wet asphalt (Burckhardt 1993)";
  constant BrakeByWire.Vehicle.Roads.Burckhardt snow = BrakeByWire.Vehicle.Roads.Burckhardt(c1=0.1946, c2=94.129, c3=0.0646)
    "Snow (Burckhardt 1993)";
  constant BrakeByWire.Vehicle.Roads.Burckhardt ice = BrakeByWire.Vehicle.Roads.Burckhardt(c1=0.05, c2=306.39, c3=0)
    "Ice (Burckhardt 1993)";
  annotation (Documentation(info="<html>
<p>mu(s) = c1 (1 - exp(-c2 s)) - c3 s for braking slip s in [0, 1]. The coefficients are Burckhardt's fits to measured
friction curves: M. Burckhardt, <i>Fahrwerktechnik: Radschlupf-Regelsysteme</i>, Vogel, W&uuml;rzburg, 1993, as tabulated by
U. Kiencke and L. Nielsen, <i>Automotive Control Systems</i>, Springer.</p>
<table border=\"1\"><tr><th>road</th><th>c1</th><th>c2</th><th>c3</th></tr>
<tr><td>dryAsphalt</td><td>1.2801</td><td>23.99</td><td>0.52</td></tr>
<tr><td>wetAsphalt</td><td>0.857</td><td>33.822</td><td>0.347</td></tr>
<tr><td>snow</td><td>0.1946</td><td>94.129</td><td>0.0646</td></tr>
<tr><td>ice</td><td>0.05</td><td>306.39</td><td>0</td></tr></table>
<p>The Python module orchestrator.physics.roads is the definition of these rows; a test holds this package to it.
Use a preset through a record parameter, e.g. <code>parameter Roads.Burckhardt road = Roads.snow</code> and
<code>c1=road.c1, c2=road.c2, c3=road.c3</code> on a corner or a tyre.</p></html>"),
    Icon(graphics={Line(points={{-80,-40},{80,-40}}, color={0,0,0}, thickness=2),
                   Line(points={{-80,-60},{-40,-20},{0,-60},{40,-20},{80,-60}}, color={0,0,0})}));
end Roads;
