within BrakeByWire.Vehicle;
model OneWheel "One-wheel vehicle: wheel inertia, quarter-car mass, Burckhardt tyre and disc brake"
  extends BrakeByWire.Vehicle.BaseClasses.QuarterCarParameters;
  extends BrakeByWire.Vehicle.BaseClasses.BrakeParameters;

  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Clamp force from the actuator"
    annotation (Placement(transformation(extent={{-130,-10},{-110,10}}), iconTransformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput v(unit="m/s") "Vehicle speed"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  BrakeByWire.Interfaces.RealOutput omega(unit="rad/s") "Wheel speed"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput slip(unit="1") "Longitudinal slip"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));

  BrakeByWire.Vehicle.DiscBrake brake(mu_pad=mu_pad, r_disc=r_disc, omega_smooth=omega_smooth) "Disc brake, both pads"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-50,0})));
  BrakeByWire.Vehicle.QuarterCar car(M=M, J_y=J_y, R_eff=R_eff, b_w=b_w, g_n=g_n, v_start=v_start, c1=c1, c2=c2, c3=c3,
    v_min=v_min) "Wheel, tyre and body"
    annotation (Placement(transformation(extent={{0,-20},{40,20}})));
equation
  connect(F_cl, brake.F_cl) annotation (Line(points={{-120,0},{-90,0},{-90,30},{-50,30},{-40,0}}, color={0,0,127}));
  connect(brake.port, car.hub) annotation (Line(points={{-50,10},{-50,-30},{-10,-30},{-10,0},{0,0}}, color={0,0,0}));
  connect(car.v, v) annotation (Line(points={{42,-12},{80,-12},{80,-60},{110,-60}}, color={0,0,127}));
  connect(car.omega, omega) annotation (Line(points={{42,12},{80,12},{80,60},{110,60}}, color={0,0,127}));
  connect(car.slip, slip) annotation (Line(points={{42,0},{110,0}}, color={0,0,127}));
  annotation (Documentation(info="<html><p>The <a href=\"modelica://BrakeByWire.Vehicle.QuarterCar\">QuarterCar</a> braked by a
<a href=\"modelica://BrakeByWire.Vehicle.DiscBrake\">DiscBrake</a> on both pads, whose torque
2 mu_pad r_disc F_cl follows the actuator's clamp force (a modulated R on the wheel's 1-junction: the clamp force does
no work, the disc's friction does). Parameter origins: <a href=\"modelica://BrakeByWire.UsersGuide.Parameters\">UsersGuide.Parameters</a>;
r_disc is an estimate.</p></html>"),
    Icon(graphics={Ellipse(extent={{-70,70},{70,-70}}, lineColor={0,0,0}, fillColor={60,60,60}, fillPattern=FillPattern.Solid),
                   Ellipse(extent={{-30,30},{30,-30}}, lineColor={0,0,0}, fillColor={200,200,200}, fillPattern=FillPattern.Solid),
                   Line(points={{-100,-72},{100,-72}}, color={0,0,0}, thickness=2),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="M=%M", lineColor={0,0,0})}));
end OneWheel;
