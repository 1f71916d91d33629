within BrakeByWire.Vehicle.BaseClasses;
partial model QuarterCarParameters "Parameters of the quarter car and its tyre, with their checks"
  parameter BrakeByWire.Units.Mass M(min=0) = 400 "Quarter-car mass (first author's model)" annotation (Dialog(tab="Vehicle", group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.MomentOfInertia J_y(min=0) = 1.17 "Wheel inertia (first author's model)" annotation (Dialog(tab="Vehicle", group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.Length R_eff(min=0) = 0.3 "Wheel effective radius (first author's model)" annotation (Dialog(tab="Vehicle", group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.RotationalDampingConstant b_w(min=0) = 0.01 "Wheel bearing damping (first author's model)" annotation (Dialog(tab="Vehicle", group="First author's model (docs/parameters.md)"));
  parameter BrakeByWire.Units.Acceleration g_n = 9.81 "Gravitational acceleration" annotation (Dialog(tab="Vehicle", group="Other"));
  parameter BrakeByWire.Units.Velocity v_start(min=0) = 27.777777777777779 "Initial vehicle speed, 100 km/h (wheel rolling without slip)" annotation (Dialog(tab="Vehicle", group="Other"));
  parameter BrakeByWire.Units.DimensionlessRatio c1 = 1.2801 "Burckhardt c1 (dry asphalt, Roads.dryAsphalt)" annotation (Dialog(tab="Vehicle", group="Road (Burckhardt, dry asphalt)"));
  parameter BrakeByWire.Units.DimensionlessRatio c2 = 23.99 "Burckhardt c2 (dry asphalt, Roads.dryAsphalt)" annotation (Dialog(tab="Vehicle", group="Road (Burckhardt, dry asphalt)"));
  parameter BrakeByWire.Units.DimensionlessRatio c3(min=0) = 0.52 "Burckhardt c3 (dry asphalt, Roads.dryAsphalt)" annotation (Dialog(tab="Vehicle", group="Road (Burckhardt, dry asphalt)"));
  parameter BrakeByWire.Units.Velocity v_min(min=0) = 0.1 "Speed below which the slip definition is regularized (numerical choice)" annotation (Dialog(tab="Numerics", group="Regularization"));
equation
  assert(M > 0, "Vehicle: M (quarter-car mass) must be positive");
  assert(J_y > 0, "Vehicle: J_y (wheel inertia) must be positive");
  assert(R_eff > 0, "Vehicle: R_eff (wheel radius) must be positive");
  assert(b_w >= 0, "Vehicle: b_w (bearing damping) must be zero or positive");
  assert(g_n > 0, "Vehicle: g_n (gravitational acceleration) must be positive");
  assert(v_start >= 0, "Vehicle: v_start (initial vehicle speed) must be zero or positive: the model brakes a vehicle moving forward");
  assert(c1 > 0 and c2 > 0 and c3 >= 0, "Vehicle: the Burckhardt coefficients must be c1 > 0, c2 > 0, c3 >= 0");
  assert(v_min > 0, "Vehicle: v_min (slip regularization speed) must be positive");
  annotation (Documentation(info="<html><p>One declaration of the quarter car's parameters for
<a href=\"modelica://BrakeByWire.Vehicle.QuarterCar\">QuarterCar</a>, <a href=\"modelica://BrakeByWire.Vehicle.OneWheel\">OneWheel</a>
and the corners (<a href=\"modelica://BrakeByWire.Vehicle.BaseClasses.PartialCorner\">PartialCorner</a>). Origins:
<a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide.Parameters</a>; the road presets:
<a href=\"modelica://BrakeByWire.Vehicle.Roads\">Roads</a>.</p></html>"),
    Icon(graphics={Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255})}));
end QuarterCarParameters;
