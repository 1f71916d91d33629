within BrakeByWire.BondGraph;
package Sensors "Effort and flow detectors"
  annotation (Documentation(info="<html><p>Signal outputs of a bond graph that take no power, as BondLib's De and Df.</p></html>"),
    Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="De Df")}));
end Sensors;
