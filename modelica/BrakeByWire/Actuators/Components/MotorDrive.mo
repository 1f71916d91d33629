within BrakeByWire.Actuators.Components;
model MotorDrive "DC motor and drive train with LuGre friction and screw, as a bond graph (shared by EMB and EWB)"
  parameter BrakeByWire.Units.Inductance L_m "Motor inductance";
  parameter BrakeByWire.Units.Resistance R_m "Motor resistance";
  parameter BrakeByWire.Units.MomentOfInertia J_m "Moment of inertia of motor, gears and screw";
  parameter BrakeByWire.Units.RotationalDampingConstant D_m "Viscous friction of the drive train";
  parameter BrakeByWire.Units.LeadPerAngle N "Force-side gear ratio N_s*N_p: linear speed per motor speed";
  parameter BrakeByWire.Units.ElectricalTorqueConstant K_t "Motor torque and back-EMF constant";
  parameter BrakeByWire.Units.RotationalSpringConstant sigma_0 "LuGre bristle stiffness";
  parameter BrakeByWire.Units.RotationalDampingConstant sigma_1 "LuGre bristle damping";
  parameter BrakeByWire.Units.RotationalDampingConstant sigma_2 "LuGre viscous coefficient";
  parameter BrakeByWire.Units.AngularVelocity omega_s "LuGre Stribeck speed";
  parameter BrakeByWire.Units.DimensionlessRatio j "LuGre Stribeck shape exponent";
  parameter BrakeByWire.Units.Torque C "Coulomb torque at no load (Eq 10d)";
  parameter BrakeByWire.Units.TorquePerForce G "Coulomb and static torque per clamp force (Eq 10d)";
  parameter BrakeByWire.Units.Torque tau_s "Static friction torque at no load";

  BrakeByWire.Interfaces.RealInput V_in(unit="V") "Motor voltage"
    annotation (Placement(transformation(extent={{-130,-10},{-110,10}}), iconTransformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealInput F_n(unit="N") "Clamp force that loads the gear train (Eq 10d)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={0,-120}),
      iconTransformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  BrakeByWire.Interfaces.PowerPort port_b "Screw output: linear motion (flow = N*omega_m out of the drive)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));

  BrakeByWire.BondGraph.Sources.MSe supply "Voltage supply"
    annotation (Placement(transformation(extent={{-70,-10},{-90,10}})));
  BrakeByWire.BondGraph.Junctions.J1 circuit(nIn=1, nOut=4) "Motor circuit: common current I_m"
    annotation (Placement(transformation(extent={{-65,-10},{-45,10}})));
  BrakeByWire.BondGraph.Elements.R winding(r=R_m) "Winding resistance R_m"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={-51,-40})));
  BrakeByWire.BondGraph.Elements.I inductance(i=L_m, p(nominal=1e-3)) "Winding inductance L_m"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-51,40})));
  BrakeByWire.BondGraph.Elements.GY motor(r=K_t) "Electromechanical conversion K_t"
    annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
  BrakeByWire.BondGraph.Junctions.J1 shaft(nIn=1, nOut=5) "Motor shaft: common speed omega_m"
    annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  BrakeByWire.BondGraph.Elements.I inertia(i=J_m, p(nominal=5e-3)) "Rotor, gear and screw inertia J_m"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={14,40})));
  BrakeByWire.BondGraph.Elements.R viscous(r=D_m) "Viscous friction D_m"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={14,-40})));
  BrakeByWire.BondGraph.Nonlinear.LuGreFriction friction(sigma_0=sigma_0, sigma_1=sigma_1, sigma_2=sigma_2,
    omega_s=omega_s, j=j, C=C, G=G, tau_s=tau_s) "LuGre friction of gears and screw"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=-90, origin={36,-40})));
  BrakeByWire.BondGraph.Sensors.Df currentSensor "Motor current I_m (flow of the circuit junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-31,40})));
  BrakeByWire.BondGraph.Sensors.Df speedSensor "Motor speed omega_m (flow of the shaft junction)"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={36,40})));
  BrakeByWire.Interfaces.RealOutput I_m(unit="A") "Motor current"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={-31,110})));
  BrakeByWire.Interfaces.RealOutput omega_m(unit="rad/s") "Motor speed"
    annotation (Placement(transformation(extent={{-10,-10},{10,10}}, rotation=90, origin={36,110})));
  BrakeByWire.BondGraph.Elements.TF screw(m=N) "Gear and screw"
    annotation (Placement(transformation(extent={{50,-10},{70,10}})));

  BrakeByWire.Units.Power P_loss = winding.lossPower + viscous.lossPower + friction.lossPower "Power dissipated in the drive";
  BrakeByWire.Units.Energy E_stored = inductance.energy + inertia.energy + friction.energy "Energy stored in the drive";
equation
  connect(V_in, supply.u) annotation (Line(points={{-120,0},{-100,0},{-100,20},{-80,20},{-80,10}}, color={0,0,127}));
  connect(F_n, friction.F_n) annotation (Line(points={{0,-120},{0,-95},{56,-95},{56,-40},{46,-40}}, color={0,0,127}));
  connect(supply.port, circuit.portsIn[1]) annotation (Line(points={{-70,0},{-59,0}}, color={0,0,0}));
  connect(circuit.portsOut[1], winding.port) annotation (Line(points={{-51,0},{-51,-30}}, color={0,0,0}));
  connect(circuit.portsOut[2], inductance.port) annotation (Line(points={{-51,0},{-51,30}}, color={0,0,0}));
  connect(circuit.portsOut[3], motor.port_a) annotation (Line(points={{-51,0},{-30,0}}, color={0,0,0}));
  connect(motor.port_b, shaft.portsIn[1]) annotation (Line(points={{-10,0},{6,0}}, color={0,0,0}));
  connect(shaft.portsOut[1], inertia.port) annotation (Line(points={{14,0},{14,30}}, color={0,0,0}));
  connect(shaft.portsOut[2], viscous.port) annotation (Line(points={{14,0},{14,-30}}, color={0,0,0}));
  connect(shaft.portsOut[3], friction.port) annotation (Line(points={{14,0},{36,0},{36,-30}}, color={0,0,0}));
  connect(shaft.portsOut[4], screw.port_a) annotation (Line(points={{14,0},{50,0}}, color={0,0,0}));
  connect(screw.port_b, port_b) annotation (Line(points={{70,0},{100,0}}, color={0,0,0}));
  connect(circuit.portsOut[4], currentSensor.port) annotation (Line(points={{-51,0},{-31,0},{-31,30}}, color={0,0,0}));
  connect(currentSensor.y, I_m) annotation (Line(points={{-31,51},{-31,110}}, color={0,0,127}));
  connect(shaft.portsOut[5], speedSensor.port) annotation (Line(points={{14,0},{36,0},{36,30}}, color={0,0,0}));
  connect(speedSensor.y, omega_m) annotation (Line(points={{36,51},{36,110}}, color={0,0,127}));
  annotation (Documentation(info="<html>
<p>Electrical 1-junction (current I_m) with the supply V_in, R_m, L_m and the gyrator K_t (Eqs 8a, 9a);
mechanical 1-junction (speed omega_m) with J_m, D_m, LuGre friction (Eq 10) and the screw transformer N = N_s N_p
(Eqs 8b-8c, 9b, 9d). All parameters are bound by the actuator that uses it.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Ellipse(extent={{-86,30},{-36,-30}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-80,22},{-42,-22}}, textString="M", lineColor={0,0,0}),
                   Rectangle(extent={{-36,10},{-20,-10}}, lineColor={0,0,0}, fillColor={160,160,160}, fillPattern=FillPattern.Solid),
                   Line(points={{-20,0},{-10,12},{0,-12},{10,12},{20,-12},{30,12},{40,-12},{50,0},{90,0}}, color={0,0,0}),
                   Text(extent={{-100,-32},{10,-58}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{20,-30},{100,-58}}, textString="K_t=%K_t", lineColor={0,0,0})}));
end MotorDrive;
