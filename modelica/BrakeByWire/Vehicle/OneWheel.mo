within BrakeByWire.Vehicle;
model OneWheel "One-wheel vehicle: wheel inertia, quarter-car mass, Burckhardt tyre and disc brake"
  parameter BrakeByWire.Units.Mass M(min=0) = 400 "Quarter-car mass (first author's model)";
  parameter BrakeByWire.Units.MomentOfInertia J_y(min=0) = 1.17 "Wheel inertia (first author's model)";
  parameter BrakeByWire.Units.Length R_eff(min=0) = 0.3 "Wheel effective radius (first author's model)";
  parameter BrakeByWire.Units.RotationalDampingConstant b_w(min=0) = 0.01 "Wheel bearing damping (first author's model)";
  parameter BrakeByWire.Units.Acceleration g_n = 9.81 "Gravitational acceleration";
  parameter BrakeByWire.Units.DimensionlessRatio mu_pad(min=0) = 0.35 "Pad-to-disc friction coefficient (first author's mu_cal)";
  parameter BrakeByWire.Units.Length r_disc(min=0) = 0.11 "Effective friction radius of the disc (estimate, low confidence)";
  parameter BrakeByWire.Units.Velocity v_start = 20 "Initial vehicle speed (wheel rolling without slip)";

  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Clamp force from the actuator"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput v(unit="m/s") "Vehicle speed"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  BrakeByWire.Interfaces.RealOutput omega(unit="rad/s") "Wheel speed"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput slip(unit="1") "Longitudinal slip"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));

  BrakeByWire.BondGraph.Junctions.J1 wheel(nIn=0, nOut=5) "Wheel: common speed omega"
    annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  BrakeByWire.BondGraph.Elements.I wheelInertia(i=J_y, p_start=J_y*v_start/R_eff) "Wheel inertia J_y"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-46,40})));
  BrakeByWire.BondGraph.Elements.R bearing(r=b_w) "Bearing damping"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-46,-40})));
  BrakeByWire.Vehicle.DiscBrake brake(mu_pad=mu_pad, r_disc=r_disc) "Disc brake"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-25,-40})));
  BrakeByWire.BondGraph.Elements.TF rolling(m=R_eff) "Wheel radius: rim speed per wheel speed"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}})));
  BrakeByWire.Vehicle.BurckhardtTyre tyre(F_z=M*g_n) "Tyre-road contact"
    annotation (Placement(transformation(extent={{20,-10},{40,10}})));
  BrakeByWire.BondGraph.Junctions.J1 body(nIn=0, nOut=3) "Vehicle body: common speed v"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=180, origin={60,0})));
  BrakeByWire.BondGraph.Sensors.Df wheelSpeed "Wheel speed (flow of the wheel junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-25,40})));
  BrakeByWire.BondGraph.Sensors.Df vehicleSpeed "Vehicle speed (flow of the body junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={56,-40})));
  BrakeByWire.BondGraph.Elements.I mass(i=M, p_start=M*v_start) "Quarter-car mass M"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={56,40})));
equation
  assert(M > 0, "OneWheel: M (quarter-car mass) must be positive");
  assert(J_y > 0, "OneWheel: J_y (wheel inertia) must be positive");
  assert(R_eff > 0, "OneWheel: R_eff (wheel radius) must be positive");
  assert(b_w >= 0, "OneWheel: b_w (bearing damping) must be zero or positive");
  assert(g_n > 0, "OneWheel: g_n (gravitational acceleration) must be positive");
  assert(mu_pad >= 0, "OneWheel: mu_pad (pad friction coefficient) must be zero or positive");
  assert(r_disc > 0, "OneWheel: r_disc (disc friction radius) must be positive");
  connect(F_cl, brake.F_cl) annotation (Line(points={{-120,0},{-100,0},{-100,-70},{-5,-70},{-5,-40},{-15,-40}}, color={0,0,127}));
  connect(wheel.portsOut[1], wheelInertia.port) annotation (Line(points={{-46,0},{-46,30}}, color={0,0,0}));
  connect(wheel.portsOut[2], bearing.port) annotation (Line(points={{-46,0},{-46,-30}}, color={0,0,0}));
  connect(wheel.portsOut[3], brake.port) annotation (Line(points={{-46,0},{-25,0},{-25,-30}}, color={0,0,0}));
  connect(wheel.portsOut[4], rolling.port_a) annotation (Line(points={{-46,0},{-10,0}}, color={0,0,0}));
  connect(rolling.port_b, tyre.port_a) annotation (Line(points={{10,0},{20,0}}, color={0,0,0}));
  connect(body.portsOut[1], mass.port) annotation (Line(points={{56,0},{56,30}}, color={0,0,0}));
  connect(body.portsOut[2], tyre.port_b) annotation (Line(points={{56,0},{40,0}}, color={0,0,0}));
  connect(wheel.portsOut[5], wheelSpeed.port) annotation (Line(points={{-46,0},{-25,0},{-25,30}}, color={0,0,0}));
  connect(wheelSpeed.y, omega) annotation (Line(points={{-25,51},{-25,60},{110,60}}, color={0,0,127}));
  connect(body.portsOut[3], vehicleSpeed.port) annotation (Line(points={{56,0},{56,-30}}, color={0,0,0}));
  connect(vehicleSpeed.y, v) annotation (Line(points={{56,-51},{56,-60},{110,-60}}, color={0,0,127}));
  connect(tyre.s, slip) annotation (Line(points={{30,11},{30,20},{90,20},{90,0},{110,0}}, color={0,0,127}));
  annotation (Documentation(info="<html><p>The wheel's kinetic energy drives the bearing, brake and tyre; the tyre
force decelerates the body. Every bond points out of the two 1-junctions, so the efforts at each sum to zero.
Parameter origins: <a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide.Parameters</a>; r_disc is an estimate.</p></html>"),
    Icon(graphics={Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid),
                   Ellipse(extent={{-30,30},{30,-30}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
                   Line(points={{-100,-72},{100,-72}}, color={0,0,0}, thickness=2),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="M=%M", lineColor={0,0,0})}));
end OneWheel;
