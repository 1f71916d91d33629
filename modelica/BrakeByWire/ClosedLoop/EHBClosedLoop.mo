within BrakeByWire.ClosedLoop;
model EHBClosedLoop "EHB under its force loop and the valve logic of Fig. 5, following the paper's step or ramp"
  extends BrakeByWire.Icons.Example;
  parameter BrakeByWire.ClosedLoop.BaseClasses.EHBDesign design = BrakeByWire.ClosedLoop.Designs.EHBInitial() "Physical parameters and designed controller (a record of ClosedLoop.Designs)"
    annotation (Dialog(group="Design"), Placement(transformation(extent={{-90,76},{-70,96}})));
  parameter BrakeByWire.Units.Force F_target = 10e3 "Final clamp force of the reference" annotation (Dialog(group="Reference"));
  parameter BrakeByWire.Units.ForceRate rate(min=0) = 0 "Ramp rate of the reference (0: the step at t = 0; 10e3: the paper's ramp)"
    annotation (Dialog(group="Reference"));
  BrakeByWire.Control.ForceReference reference(F_target=F_target, rate=rate) "Clamp-force reference: step or ramp"
    annotation (Placement(transformation(extent={{-90,50},{-70,70}})));
  BrakeByWire.Control.Sampler sampleReference(Ts=design.Ts) "F_ref held over each sample"
    annotation (Placement(transformation(extent={{-60,50},{-40,70}})));
  BrakeByWire.Control.Sampler sample_F_cl(Ts=design.Ts) "Measured F_cl held over each sample"
    annotation (Placement(transformation(extent={{-60,10},{-40,30}})));
  BrakeByWire.Control.EHBController controller(Ts=design.Ts, A_force=design.A_force, B_force=design.B_force, C_force=design.C_force, D_force=design.D_force, k_aw_force=design.k_aw_force, deadband=design.deadband)
    "The cascade with the design's coefficients"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}})));
  BrakeByWire.Actuators.EHB ehb(V_cyl=design.V_cyl, S_b=design.S_b, S_p=design.S_p, m_p=design.m_p, K_cal=design.K_cal, S_d=design.S_d, P_in=design.P_in, C_d=design.C_d, rho=design.rho, beta_hf=design.beta_hf, b_p=design.b_p, x_0=design.x_0, dp_smooth=design.dp_smooth)
    "The actuator with the design's physical parameters"
    annotation (Placement(transformation(extent={{40,-20},{80,20}})));
  BrakeByWire.Interfaces.RealOutput F_cl(unit="N") "Clamp force"
    annotation (Placement(transformation(extent={{100,75},{120,95}})));
  BrakeByWire.Interfaces.RealOutput P_usage(unit="W") "Power used (the paper's)"
    annotation (Placement(transformation(extent={{100,53},{120,73}})));
  BrakeByWire.Interfaces.RealOutput E_usage(unit="J") "Energy used, the integral of P_usage"
    annotation (Placement(transformation(extent={{100,31},{120,51}})));
  BrakeByWire.Interfaces.RealOutput P_cyl(unit="Pa") "Cylinder pressure"
    annotation (Placement(transformation(extent={{100,9},{120,29}})));
  BrakeByWire.Interfaces.RealOutput u_b(unit="1") "Build-valve duty ratio"
    annotation (Placement(transformation(extent={{100,-13},{120,7}})));
  BrakeByWire.Interfaces.RealOutput u_d(unit="1") "Dump-valve duty ratio"
    annotation (Placement(transformation(extent={{100,-35},{120,-15}})));
  BrakeByWire.Interfaces.RealOutput F_ref(unit="N") "Clamp-force reference"
    annotation (Placement(transformation(extent={{100,-57},{120,-37}})));
equation
  connect(reference.F_ref, sampleReference.u) annotation (Line(points={{-69,60},{-62,60}}, color={0,0,127}));
  connect(sampleReference.y, controller.F_ref) annotation (Line(points={{-39,60},{-31.5,60},{-31.5,12},{-24,12}}, color={0,0,127}));
  connect(ehb.F_cl, sample_F_cl.u) annotation (Line(points={{82,12},{88,12},{88,-84},{-68,-84},{-68,20},{-62,20}}, color={0,0,127}));
  connect(sample_F_cl.y, controller.F_cl) annotation (Line(points={{-39,20},{-31.5,20},{-31.5,-12},{-24,-12}}, color={0,0,127}));
  connect(controller.u_b, ehb.u_b) annotation (Line(points={{22,12},{36,12}}, color={0,0,127}));
  connect(controller.u_d, ehb.u_d) annotation (Line(points={{22,0},{32,0},{32,-4},{36,-4}}, color={0,0,127}));
  connect(ehb.F_cl, F_cl) annotation (Line(points={{82,12},{96,12},{96,85},{110,85}}, color={0,0,127}));
  connect(ehb.P_usage, P_usage) annotation (Line(points={{82,6},{96,6},{96,63},{110,63}}, color={0,0,127}));
  connect(ehb.E_usage, E_usage) annotation (Line(points={{82,0},{96,0},{96,41},{110,41}}, color={0,0,127}));
  connect(ehb.P_cyl, P_cyl) annotation (Line(points={{82,-6},{96,-6},{96,19},{110,19}}, color={0,0,127}));
  connect(controller.u_b, u_b) annotation (Line(points={{22,12},{69,12},{69,-3},{110,-3}}, color={0,0,127}));
  connect(controller.u_d, u_d) annotation (Line(points={{22,0},{69,0},{69,-25},{110,-25}}, color={0,0,127}));
  connect(reference.F_ref, F_ref) annotation (Line(points={{-69,60},{20.5,60},{20.5,-47},{110,-47}}, color={0,0,127}));
  annotation (experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=5e-5),
    Icon(graphics={Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255})}),
    Documentation(info="<html>
<p>The paper's EHB experiment (Figures 12-13, Tables 2-3): <code>Actuators.EHB</code> under
<code>Control.EHBController</code> (the force loop with its anti-windup, the build valve's duty ratio limited
to [0, 1] and the valve logic of Fig. 5: <code>u_d = 1 - u_b</code>, both closed in the 100 N dead band),
following <code>Control.ForceReference</code>.</p>
<p>Set <code>rate = 0</code> (default) for the 10 kN step at t = 0, <code>rate = 10e3</code> for the paper's
10 kN/s ramp; <code>F_target</code> is the final force. <code>design</code> is the parameter set: a record of
<code>ClosedLoop.Designs</code> (default <code>Designs.EHBInitial()</code>, Table 1's initial set; e.g.
<code>design = BrakeByWire.ClosedLoop.Designs.EHBPaperNL()</code> for the paper's nonlinear-model optimum).
The experiment annotation runs 2 s with an output interval of one control sample (50 us).</p>
<p>The controller samples at 20 kHz; the <code>Sampler</code> blocks hold the reference and the measurements
over each sample, so the commands are held too, as in <code>orchestrator.loop.fastloop</code>. Built by
<code>make fmus</code> as <code>fmus/EHBClosedLoop.fmu</code>; <code>make closed-loops</code> compares its step and
ramp with <code>fastloop.run</code> for every set (energy, peak power, settling time, overshoot).</p>
</html>"));
end EHBClosedLoop;
