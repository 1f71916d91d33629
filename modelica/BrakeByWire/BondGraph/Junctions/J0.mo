within BrakeByWire.BondGraph.Junctions;
model J0 "0-junction: common effort, flows into the junction sum to zero"
  parameter Integer n = 2 "Number of bonds" annotation (Dialog(connectorSizing=true));
  BrakeByWire.Interfaces.PowerPort ports[n] "Bonds (flow positive into the junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  Real e "Common effort";
equation
  for k in 1:n loop
    ports[k].e = e;
  end for;
  sum(ports.f) = 0;
  annotation (Documentation(info="<html><p>All bonds share one effort; the flows into the junction add to zero,
so the junction neither stores nor dissipates power.</p></html>"),
    Icon(graphics={Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-30,30},{30,-30}}, textString="0", lineColor={0,0,0}), Text(extent={{-100,100},{100,45}}, textString="%name", lineColor={0,0,255})}));
end J0;
