within BrakeByWire.Examples;
model EWBVoltageSteps "EWB open loop: 2 V applied at 0.1 s, removed at 0.8 s, -2 V from 1.4 s"
  extends BrakeByWire.Icons.Example;
  BrakeByWire.Actuators.EWB ewb "Actuator with Table 1's initial set (open-loop unstable wedge)"
    annotation (Placement(transformation(extent={{0,-20},{40,20}})));
  BrakeByWire.Blocks.Step apply(height=2, startTime=0.1) "Apply"
    annotation (Placement(transformation(extent={{-90,30},{-70,50}})));
  BrakeByWire.Blocks.Step hold(height=-2, startTime=0.8) "Hold"
    annotation (Placement(transformation(extent={{-90,0},{-70,20}})));
  BrakeByWire.Blocks.Step release(height=-2, startTime=1.4) "Release"
    annotation (Placement(transformation(extent={{-90,-40},{-70,-20}})));
  BrakeByWire.Blocks.Add applyHold "Apply and hold"
    annotation (Placement(transformation(extent={{-50,10},{-30,30}})));
  BrakeByWire.Blocks.Add voltage "Motor voltage"
    annotation (Placement(transformation(extent={{-20,-10},{-10,0}})));
equation
  connect(apply.y, applyHold.u1) annotation (Line(points={{-69,40},{-60.5,40},{-60.5,26},{-52,26}}, color={0,0,127}));
  connect(hold.y, applyHold.u2) annotation (Line(points={{-69,10},{-60.5,10},{-60.5,14},{-52,14}}, color={0,0,127}));
  connect(applyHold.y, voltage.u1) annotation (Line(points={{-29,20},{-25,20},{-25,-2},{-21,-2}}, color={0,0,127}));
  connect(release.y, voltage.u2) annotation (Line(points={{-69,-30},{-45,-30},{-45,-8},{-21,-8}}, color={0,0,127}));
  connect(voltage.y, ewb.V_in) annotation (Line(points={{-9.5,-5},{-6.75,-5},{-6.75,0},{-4,0}}, color={0,0,127}));
  annotation (experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-4),
    Documentation(info="<html><p>The wedge is driven in, held by friction with the motor off, then pulled back.</p></html>"));
end EWBVoltageSteps;
