within BrakeByWire;
package Vehicle "One-wheel vehicle model of the paper's bond graphs"
  annotation (Documentation(info="<html><p>Wheel inertia, quarter-car point mass and a Burckhardt tyre, braked by a disc brake
whose torque follows from an actuator's clamp force.</p></html>"),
    Icon(graphics={Ellipse(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, fillColor={80,80,80}, fillPattern=FillPattern.Solid)}));
end Vehicle;
