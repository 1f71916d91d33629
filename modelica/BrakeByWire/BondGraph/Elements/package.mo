within BrakeByWire.BondGraph;
package Elements "Linear bond-graph elements: R, C, I, TF, MTF, GY"
  annotation (Documentation(info="<html><p>Domain-neutral linear elements. Units follow from the bonds they sit on,
so the element parameters carry none; the actuator models bind them to parameters with SI units.</p></html>"),
    Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="RCI")}));
end Elements;
