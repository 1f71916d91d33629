within BrakeByWire.Vehicle.BaseClasses;
partial model PartialCorner "The vehicle side of a corner: quarter car, its parameters, outputs and energies"
  extends BrakeByWire.Vehicle.BaseClasses.QuarterCarParameters;
  extends BrakeByWire.Vehicle.BaseClasses.BrakeParameters;

  BrakeByWire.Interfaces.RealOutput v(unit="m/s") "Vehicle speed"
    annotation (Placement(transformation(extent={{100,-90},{120,-70}})));
  BrakeByWire.Interfaces.RealOutput omega(unit="rad/s") "Wheel speed"
    annotation (Placement(transformation(extent={{100,-110},{120,-90}})));
  BrakeByWire.Interfaces.RealOutput slip(unit="1") "Longitudinal slip"
    annotation (Placement(transformation(extent={{100,-130},{120,-110}})));
  BrakeByWire.Interfaces.RealOutput x(unit="m") "Distance travelled"
    annotation (Placement(transformation(extent={{100,-150},{120,-130}})));
  BrakeByWire.Interfaces.RealOutput T_b(unit="N.m") "Brake torque on the wheel"
    annotation (Placement(transformation(extent={{100,-170},{120,-150}})));
  BrakeByWire.Interfaces.RealOutput E_brake(unit="J", start=0, fixed=true, nominal=1e5) "Brake work, the integral of T_b omega"
    annotation (Placement(transformation(extent={{100,-190},{120,-170}})));
  BrakeByWire.Interfaces.RealOutput E_tyre(unit="J") "Energy dissipated in the tyre's contact patch"
    annotation (Placement(transformation(extent={{100,-210},{120,-190}})));

  BrakeByWire.Vehicle.QuarterCar car(M=M, J_y=J_y, R_eff=R_eff, b_w=b_w, g_n=g_n, v_start=v_start, c1=c1, c2=c2, c3=c3,
    v_min=v_min) "Wheel, tyre and body"
    annotation (Placement(transformation(extent={{40,-180},{80,-140}})));
  BrakeByWire.Units.Energy E_bearing = car.E_bearing "Energy dissipated in the wheel bearing";
equation
  connect(car.v, v) annotation (Line(points={{82,-172},{90,-172},{90,-80},{110,-80}}, color={0,0,127}));
  connect(car.omega, omega) annotation (Line(points={{82,-148},{94,-148},{94,-100},{110,-100}}, color={0,0,127}));
  connect(car.slip, slip) annotation (Line(points={{82,-160},{96,-160},{96,-120},{110,-120}}, color={0,0,127}));
  connect(car.x, x) annotation (Line(points={{82,-178},{98,-178},{98,-140},{110,-140}}, color={0,0,127}));
  T_b = car.T_b;
  der(E_brake) = car.P_brake;
  E_tyre = car.E_tyre;
  annotation (Documentation(info="<html><p>The corner's vehicle parameters (the names of orchestrator.physics.parameters' \"Vehicle\"
table), the <a href=\"modelica://BrakeByWire.Vehicle.QuarterCar\">QuarterCar</a> and the outputs v, omega, slip, x, T_b,
E_brake, E_tyre. A corner extends an actuator and this class, and bonds its brake to <code>car.hub</code>.</p></html>"),
    Icon(graphics={Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255})}));
end PartialCorner;
