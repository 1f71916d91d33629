within BrakeByWire;
package Icons "Icons"
  annotation (Documentation(info="<html><p>Icon classes.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0})}));
end Icons;
