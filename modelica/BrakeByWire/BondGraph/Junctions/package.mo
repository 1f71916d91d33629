within BrakeByWire.BondGraph;
package Junctions "0- and 1-junctions with any number of bonds"
  annotation (Documentation(info="<html><p>Power-conserving junctions.</p></html>"),
    Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="0 1")}));
end Junctions;
