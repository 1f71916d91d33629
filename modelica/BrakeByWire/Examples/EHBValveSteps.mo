within BrakeByWire.Examples;
model EHBValveSteps "EHB open loop: build valve opened, closed to hold, then dump valve opened"
  extends BrakeByWire.Icons.Example;
  BrakeByWire.Actuators.EHB ehb "Actuator with Table 1's initial set"
    annotation (Placement(transformation(extent={{0,-20},{40,20}})));
  BrakeByWire.Blocks.Step buildOpen(height=0.2, startTime=0.05) "Build valve to 20 % at 0.05 s"
    annotation (Placement(transformation(extent={{-90,30},{-70,50}})));
  BrakeByWire.Blocks.Step buildClose(height=-0.2, startTime=0.3) "Build valve closed at 0.3 s"
    annotation (Placement(transformation(extent={{-90,0},{-70,20}})));
  BrakeByWire.Blocks.Add buildDuty "Build valve duty ratio"
    annotation (Placement(transformation(extent={{-50,10},{-30,30}})));
  BrakeByWire.Blocks.Step dumpOpen(height=0.2, startTime=1.0) "Dump valve to 20 % at 1 s"
    annotation (Placement(transformation(extent={{-90,-40},{-70,-20}})));
equation
  connect(buildOpen.y, buildDuty.u1) annotation (Line(points={{-69,40},{-60.5,40},{-60.5,26},{-52,26}}, color={0,0,127}));
  connect(buildClose.y, buildDuty.u2) annotation (Line(points={{-69,10},{-60.5,10},{-60.5,14},{-52,14}}, color={0,0,127}));
  connect(buildDuty.y, ehb.u_b) annotation (Line(points={{-29,20},{-16.5,20},{-16.5,12},{-4,12}}, color={0,0,127}));
  connect(dumpOpen.y, ehb.u_d) annotation (Line(points={{-69,-30},{-36.5,-30},{-36.5,-4},{-4,-4}}, color={0,0,127}));
  annotation (experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-4),
    Documentation(info="<html><p>Pressure builds through the build valve, holds with both valves closed and falls through the dump valve.</p></html>"));
end EHBValveSteps;
