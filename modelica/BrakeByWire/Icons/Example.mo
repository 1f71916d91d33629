within BrakeByWire.Icons;
partial class Example "Icon of an example model"
  annotation (Documentation(info="<html><p>Green triangle on white.</p></html>"),
    Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Polygon(points={{-36,60},{64,0},{-36,-60},{-36,60}}, lineColor={0,0,0}, fillColor={0,160,0}, fillPattern=FillPattern.Solid)}));
end Example;
