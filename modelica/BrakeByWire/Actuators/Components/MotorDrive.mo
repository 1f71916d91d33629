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
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealInput F_n(unit="N") "Clamp force that loads the gear train (Eq 10d)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  BrakeByWire.Interfaces.PowerPort port_b "Screw output: linear motion (flow = N*omega_m out of the drive)"
    annotation (Placement(transformation(extent={{90,-10},{110,10}})));

  BrakeByWire.BondGraph.Sources.MSe supply "Voltage supply"
    annotation (Placement(transformation(extent={{-90,-10},{-70,10}})));
  BrakeByWire.BondGraph.Junctions.J1 circuit(nIn=1, nOut=4) "Motor circuit: common current I_m"
    annotation (Placement(transformation(extent={{-60,-10},{-40,10}})));
  BrakeByWire.BondGraph.Elements.R winding(r=R_m) "Winding resistance R_m"
    annotation (Placement(transformation(extent={{-60,20},{-40,40}})));
  BrakeByWire.BondGraph.Elements.I inductance(i=L_m) "Winding inductance L_m"
    annotation (Placement(transformation(extent={{-60,-40},{-40,-20}})));
  BrakeByWire.BondGraph.Elements.GY motor(r=K_t) "Electromechanical conversion K_t"
    annotation (Placement(transformation(extent={{-30,-10},{-10,10}})));
  BrakeByWire.BondGraph.Junctions.J1 shaft(nIn=1, nOut=5) "Motor shaft: common speed omega_m"
    annotation (Placement(transformation(extent={{0,-10},{20,10}})));
  BrakeByWire.BondGraph.Elements.I inertia(i=J_m) "Rotor, gear and screw inertia J_m"
    annotation (Placement(transformation(extent={{0,20},{20,40}})));
  BrakeByWire.BondGraph.Elements.R viscous(r=D_m) "Viscous friction D_m"
    annotation (Placement(transformation(extent={{0,-40},{20,-20}})));
  BrakeByWire.BondGraph.Nonlinear.LuGreFriction friction(sigma_0=sigma_0, sigma_1=sigma_1, sigma_2=sigma_2,
    omega_s=omega_s, j=j, C=C, G=G, tau_s=tau_s) "LuGre friction of gears and screw"
    annotation (Placement(transformation(extent={{20,-70},{40,-50}})));
  BrakeByWire.BondGraph.Sensors.Df currentSensor "Motor current I_m (flow of the circuit junction)";
  BrakeByWire.BondGraph.Sensors.Df speedSensor "Motor speed omega_m (flow of the shaft junction)";
  BrakeByWire.Interfaces.RealOutput I_m(unit="A") "Motor current";
  BrakeByWire.Interfaces.RealOutput omega_m(unit="rad/s") "Motor speed";
  BrakeByWire.BondGraph.Elements.TF screw(m=N) "Gear and screw"
    annotation (Placement(transformation(extent={{50,-10},{70,10}})));

  BrakeByWire.Units.Power P_loss = winding.lossPower + viscous.lossPower + friction.lossPower "Power dissipated in the drive";
  BrakeByWire.Units.Energy E_stored = inductance.energy + inertia.energy + friction.energy "Energy stored in the drive";
equation
  connect(V_in, supply.u);
  connect(F_n, friction.F_n);
  connect(supply.port, circuit.portsIn[1]);
  connect(circuit.portsOut[1], winding.port);
  connect(circuit.portsOut[2], inductance.port);
  connect(circuit.portsOut[3], motor.port_a);
  connect(motor.port_b, shaft.portsIn[1]);
  connect(shaft.portsOut[1], inertia.port);
  connect(shaft.portsOut[2], viscous.port);
  connect(shaft.portsOut[3], friction.port);
  connect(shaft.portsOut[4], screw.port_a);
  connect(screw.port_b, port_b);
  connect(circuit.portsOut[4], currentSensor.port);
  connect(currentSensor.y, I_m);
  connect(shaft.portsOut[5], speedSensor.port);
  connect(speedSensor.y, omega_m);
  annotation (Documentation(info="<html>
<p>Electrical 1-junction (current I_m) with the supply V_in, R_m, L_m and the gyrator K_t (Eqs 8a, 9a);
mechanical 1-junction (speed omega_m) with J_m, D_m, LuGre friction (Eq 10) and the screw transformer N = N_s N_p
(Eqs 8b-8c, 9b, 9d). All parameters are bound by the actuator that uses it.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,30},{90,-30}}, textString="M")}));
end MotorDrive;
