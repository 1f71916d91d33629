within BrakeByWire.Icons;
partial package UnitsPackage "Icon of a package of physical types"
  annotation (Documentation(info="<html><p>A package icon with a unit symbol.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={245,245,245}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,50},{90,-50}}, textString="[SI]", lineColor={0,0,0})}));
end UnitsPackage;
