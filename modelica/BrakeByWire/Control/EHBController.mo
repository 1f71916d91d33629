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
    k_aw=k_aw_force) "Force controller";
  BrakeByWire.Control.Limiter valveLimit(lower=0, upper=1) "Duty-ratio range of the build valve";
  BrakeByWire.Blocks.Feedback forceError "Force error F_ref - F_cl";
  BrakeByWire.Control.ValveLogic valves(deadband=deadband) "Build and dump valves, both closed in the dead band";
  BrakeByWire.Blocks.Constant noFeedforward(k=0) "No feed-forward";
  BrakeByWire.Blocks.BooleanConstant running(k=false) "The controller is never held";
equation
  connect(F_ref, forceError.u1);
  connect(F_cl, forceError.u2);
  connect(forceError.y, force.e);
  connect(noFeedforward.y, force.u_ff);
  connect(running.y, force.hold);
  connect(force.u, valveLimit.u);
  connect(valveLimit.y, force.u_sat);
  connect(force.u, u_ctrl);
  connect(forceError.y, valves.e);
  connect(valveLimit.y, valves.u);
  connect(valves.u_b, u_b);
  connect(valves.u_d, u_d);
  annotation (Documentation(info="<html>
<p><code>orchestrator.closed_loop._ehb_step</code> as a block: the force controller's limited output drives the
build valve and <code>u_d = 1 - u_b</code> the dump valve; while the force error is inside the dead band both
valves are closed (Fig. 5) and the controller keeps running.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="u_b u_d")}));
end EHBController;
