within BrakeByWire.BondGraph.Junctions;
model J1 "1-junction: common flow, efforts of the inward bonds equal those of the outward bonds"
  parameter Integer nIn = 1 "Number of bonds whose power points into the junction" annotation (Dialog(connectorSizing=true));
  parameter Integer nOut = 1 "Number of bonds whose power points out of the junction" annotation (Dialog(connectorSizing=true));
  BrakeByWire.Interfaces.PowerPort portsIn[nIn] "Inward bonds (their flow into the junction is the common flow)"
    annotation (Placement(transformation(extent={{-50,-10},{-30,10}})));
  BrakeByWire.Interfaces.PowerPort portsOut[nOut] "Outward bonds (their flow out of the junction is the common flow)"
    annotation (Placement(transformation(extent={{30,-10},{50,10}})));
  Real f "Common flow";
equation
  for k in 1:nIn loop
    portsIn[k].f = f;
  end for;
  for k in 1:nOut loop
    portsOut[k].f = -f;
  end for;
  sum(portsIn.e) = sum(portsOut.e);
  annotation (Documentation(info="<html><p>All bonds share one flow. The half-arrow of each bond is expressed by the
port it is connected to: power enters through <code>portsIn</code> and leaves through <code>portsOut</code>, so the
efforts satisfy sum(portsIn.e) = sum(portsOut.e) and the junction conserves power.</p></html>"),
    Icon(graphics={Ellipse(extent={{-40,40},{40,-40}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid), Text(extent={{-30,30},{30,-30}}, textString="1", lineColor={0,0,0}), Text(extent={{-100,100},{100,45}}, textString="%name", lineColor={0,0,255})}));
end J1;
