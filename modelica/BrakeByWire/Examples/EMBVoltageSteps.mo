within BrakeByWire.Examples;
model EMBVoltageSteps "EMB open loop: 2 V from 0.05 s, 0 V from 0.6 s to hold, -1 V from 1.2 s to release"
  extends BrakeByWire.Icons.Example;
  BrakeByWire.Actuators.EMB emb "Actuator with Table 1's initial set"
    annotation (Placement(transformation(extent={{0,-20},{40,20}})));
  BrakeByWire.Blocks.Step apply(height=2, startTime=0.05) "Apply"
    annotation (Placement(transformation(extent={{-90,30},{-70,50}})));
  BrakeByWire.Blocks.Step hold(height=-2, startTime=0.6) "Hold"
    annotation (Placement(transformation(extent={{-90,0},{-70,20}})));
  BrakeByWire.Blocks.Step release(height=-1, startTime=1.2) "Release"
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
  connect(voltage.y, emb.V_in) annotation (Line(points={{-9.5,-5},{-6.75,-5},{-6.75,0},{-4,0}}, color={0,0,127}));
  annotation (experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=1e-4),
    Documentation(info="<html><p>The motor closes the clearance, builds clamp force until it stalls against the caliper,
holds it by friction with the motor off, then reverses and releases.</p></html>"));
end EMBVoltageSteps;
