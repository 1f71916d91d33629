within BrakeByWire.Icons;
partial class Information "Icon of a documentation class"
  annotation (Documentation(info="<html><p>A blue letter i in a circle, for the classes of the User's Guide.</p></html>"),
    Icon(graphics={Ellipse(extent={{-100,100},{100,-100}}, lineColor={75,138,73}, fillColor={75,138,73}, fillPattern=FillPattern.Solid),
                   Ellipse(extent={{-12,72},{12,48}}, lineColor={255,255,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Rectangle(extent={{-12,30},{12,-70}}, lineColor={255,255,255}, fillColor={255,255,255}, fillPattern=FillPattern.Solid)}));
end Information;
