within BrakeByWire.Control;
block EHBController "EHB force loop with the valve logic of Fig. 5: u_b from the controller, u_d = 1 - u_b, both closed in the dead band"
  parameter BrakeByWire.Units.Time Ts(min=0) = 5e-5 "Sample period (20 kHz)";
  parameter Integer n_force(min=1) = 4 "Order of the force controller (maximum; padded with zeros)";
  parameter Real[n_force, n_force] A_force = zeros(n_force, n_force) "Force controller: state matrix";
  parameter Real[n_force] B_force = zeros(n_force) "Force controller: input matrix";
  parameter Real[n_force] C_force = zeros(n_force) "Force controller: output matrix";
  parameter Real D_force = 0 "Force controller: feed-through [1/N]";
  parameter Real k_aw_force = 0 "Force controller: anti-windup gain [N]";
  parameter BrakeByWire.Units.Force deadband(min=0) = 100 "Both valves close while |F_ref - F_cl| is below this";
  BrakeByWire.Interfaces.RealInput F_ref(unit="N") "Clamp-force reference"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Measured clamp force"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.RealOutput u_b(unit="1") "Build-valve duty ratio"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput u_d(unit="1") "Dump-valve duty ratio"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Interfaces.RealOutput u_ctrl(unit="1") "Force controller output before the limiter"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
  BrakeByWire.Control.SampledStateSpace force(n=n_force, Ts=Ts, A=A_force, B=B_force, C=C_force, D=D_force,
    k_aw=k_aw_force) "Force controller"
    annotation (Placement(transformation(extent={{-38,52},{-22,68}})));
  BrakeByWire.Control.Limiter valveLimit(lower=0, upper=1) "Duty-ratio range of the build valve"
    annotation (Placement(transformation(extent={{2,52},{18,68}})));
  BrakeByWire.Blocks.Feedback forceError "Force error F_ref - F_cl"
    annotation (Placement(transformation(extent={{-78,52},{-62,68}})));
  BrakeByWire.Control.ValveLogic valves(deadband=deadband) "Build and dump valves, both closed in the dead band"
    annotation (Placement(transformation(extent={{42,12},{58,28}})));
  BrakeByWire.Blocks.Constant noFeedforward(k=0) "No feed-forward"
    annotation (Placement(transformation(extent={{-63,77},{-47,93}})));
  BrakeByWire.Blocks.BooleanConstant running(k=false) "The controller is never held"
    annotation (Placement(transformation(extent={{-63,27},{-47,43}})));
equation
  connect(F_ref, forceError.u1) annotation (Line(points={{-120,60},{-79.6,60}}, color={0,0,127}));
  connect(F_cl, forceError.u2) annotation (Line(points={{-120,-60},{-70,-60},{-70,50.4}}, color={0,0,127}));
  connect(forceError.y, force.e) annotation (Line(points={{-61.2,60},{-39.6,60}}, color={0,0,127}));
  connect(noFeedforward.y, force.u_ff) annotation (Line(points={{-46.2,85},{-42.9,85},{-42.9,64.8},{-39.6,64.8}}, color={0,0,127}));
  connect(running.y, force.hold) annotation (Line(points={{-46.2,35},{-42.9,35},{-42.9,55.2},{-39.6,55.2}}, color={255,0,255}));
  connect(force.u, valveLimit.u) annotation (Line(points={{-21.2,60},{0.4,60}}, color={0,0,127}));
  connect(valveLimit.y, force.u_sat) annotation (Line(points={{18.8,60},{24,60},{24,48},{-30,48},{-30,50.4}}, color={0,0,127}));
  connect(force.u, u_ctrl) annotation (Line(points={{-21.2,60},{-15,60},{-15,-60},{110,-60}}, color={0,0,127}));
  connect(forceError.y, valves.e) annotation (Line(points={{-61.2,60},{-59,60},{-59,46},{30,46},{30,24.8},{40.4,24.8}}, color={0,0,127}));
  connect(valveLimit.y, valves.u) annotation (Line(points={{18.8,60},{24,60},{24,15.2},{40.4,15.2}}, color={0,0,127}));
  connect(valves.u_b, u_b) annotation (Line(points={{58.8,24.8},{84.4,24.8},{84.4,60},{110,60}}, color={0,0,127}));
  connect(valves.u_d, u_d) annotation (Line(points={{58.8,15.2},{84.4,15.2},{84.4,0},{110,0}}, color={0,0,127}));
  annotation (Documentation(info="<html>
<p><code>orchestrator.control.steps.ehb_step</code> as a block: the force controller's limited output drives the
build valve and <code>u_d = 1 - u_b</code> the dump valve; while the force error is inside the dead band both
valves are closed (Fig. 5) and the controller keeps running.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="u_b u_d"),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="Ts=%Ts", lineColor={0,0,0})}));
end EHBController;
