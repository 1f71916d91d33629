within BrakeByWire;
package Interfaces "Connectors and partial models"
  annotation (Documentation(info="<html><p>The bond-graph power port and the signal connectors used by the library.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={200,200,255}, fillPattern=FillPattern.Solid)}));
end Interfaces;
