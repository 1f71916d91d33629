within BrakeByWire;
package Blocks "Signal blocks of the examples and the controllers"
  annotation (Documentation(info="<html><p>Minimal signal blocks (after the MSL's Blocks) so the library needs no other library.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,127})}));
end Blocks;
