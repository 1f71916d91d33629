within BrakeByWire.Vehicle.BaseClasses;
partial model BrakeParameters "Parameters of the disc brake's pads, with their checks"
  parameter BrakeByWire.Units.DimensionlessRatio mu_pad(min=0) = 0.35 "Pad-to-disc friction coefficient (first author's mu_cal)" annotation (Dialog(tab="Vehicle", group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.Length r_disc(min=0) = 0.11 "Effective friction radius of the disc (estimate, low confidence)" annotation (Dialog(tab="Vehicle", group="Estimates (docs/parameters.md)"));
  parameter BrakeByWire.Units.AngularVelocity omega_smooth(min=0) = 0.1 "Wheel speed below which the brake torque is regularized (numerical choice)" annotation (Dialog(tab="Numerics", group="Regularization"));
equation
  assert(mu_pad >= 0, "Vehicle: mu_pad (pad friction coefficient) must be zero or positive");
  assert(r_disc > 0, "Vehicle: r_disc (disc friction radius) must be positive");
  assert(omega_smooth > 0, "Vehicle: omega_smooth (brake torque regularization speed) must be positive");
  annotation (Documentation(info="<html><p>One declaration of the brake's parameters for
<a href=\"modelica://BrakeByWire.Vehicle.OneWheel\">OneWheel</a> and the corners.</p></html>"),
    Icon(graphics={Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255})}));
end BrakeParameters;
