within BrakeByWire;
package Blocks "Signal sources for the examples"
  annotation (Documentation(info="<html><p>Minimal signal blocks so the library needs no other library.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,127})}));
end Blocks;
