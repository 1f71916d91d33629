within BrakeByWire.BondGraph;
package Sources "Effort and flow sources, constant and modulated"
  annotation (Documentation(info="<html><p>Each source exposes <code>power</code>, the power it delivers into the bond graph.</p></html>"),
    Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="S")}));
end Sources;
