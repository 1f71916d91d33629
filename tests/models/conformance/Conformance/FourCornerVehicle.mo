within Conformance;
model FourCornerVehicle "A vehicle of four OneWheel corners as a component array, braked by four EMBs through a for-loop of connects"
  parameter Integer n = 4 "Number of corners (front left, front right, rear left, rear right)";
  parameter Real V_apply[n](each unit="V") = {2.0, 1.9, 1.6, 1.5} "Each corner's motor voltage from t_apply on";
  parameter Real M[n](each unit="kg") = {430, 420, 380, 370} "Each corner's share of the vehicle mass";
  parameter Real t_apply(unit="s") = 0.05 "Time the brakes are applied";
  BrakeByWire.Blocks.Step apply[n](height = V_apply, each startTime = t_apply) "Motor voltage of each corner"
    annotation (Placement(transformation(extent={{-90,-10},{-70,10}})));
  BrakeByWire.Actuators.EMB emb[n] "Each corner's actuator (Table 1's initial set)"
    annotation (Placement(transformation(extent={{-40,-20},{0,20}})));
  BrakeByWire.Vehicle.OneWheel corner[n](M = M) "The corners"
    annotation (Placement(transformation(extent={{30,-20},{70,20}})));
  output Real F_cl[n](each unit="N") "Clamp forces";
  output Real v[n](each unit="m/s") "Corner speeds";
  output Real omega[n](each unit="rad/s") "Wheel speeds";
  output Real slip[n](each unit="1") "Longitudinal slips";
equation
  for i in 1:n loop
    connect(apply[i].y, emb[i].V_in) annotation (Line(points={{-69,0},{-44,0}}, color={0,0,127}));
    connect(emb[i].F_cl, corner[i].F_cl) annotation (Line(points={{2,12},{14,12},{14,0},{26,0}}, color={0,0,127}));
    F_cl[i] = emb[i].F_cl;
    v[i] = corner[i].v;
    omega[i] = corner[i].omega;
    slip[i] = corner[i].slip;
  end for;
  annotation (experiment(StartTime=0, StopTime=1, Tolerance=1e-6, Interval=1e-3),
    Documentation(info="<html><p>Four independent corners: each is <code>Conformance.SingleCorner</code> with its own
voltage and mass, so the vehicle's run must equal four single-corner runs (tests/compiler/test_conformance.py).</p></html>"));
end FourCornerVehicle;
