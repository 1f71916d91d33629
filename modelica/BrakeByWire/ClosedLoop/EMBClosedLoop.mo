within BrakeByWire.ClosedLoop;
model EMBClosedLoop "EMB under its cascade of Fig. 3 (force, speed and current loops, friction feed-forward, clearance approach), following the paper's step or ramp"
  extends BrakeByWire.Icons.Example;
  parameter BrakeByWire.ClosedLoop.BaseClasses.EMBDesign design = BrakeByWire.ClosedLoop.Designs.EMBInitial() "Physical parameters and designed controller (a record of ClosedLoop.Designs)"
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
  BrakeByWire.Control.Sampler sample_omega_m(Ts=design.Ts) "Measured omega_m held over each sample"
    annotation (Placement(transformation(extent={{-60,-30},{-40,-10}})));
  BrakeByWire.Control.Sampler sample_I_m(Ts=design.Ts) "Measured I_m held over each sample"
    annotation (Placement(transformation(extent={{-60,-70},{-40,-50}})));
  BrakeByWire.Control.MotorController controller(Ts=design.Ts, A_current=design.A_current, B_current=design.B_current, C_current=design.C_current, D_current=design.D_current, A_speed=design.A_speed, B_speed=design.B_speed, C_speed=design.C_speed, D_speed=design.D_speed, A_force=design.A_force, B_force=design.B_force, C_force=design.C_force, D_force=design.D_force, k_aw_current=design.k_aw_current, k_aw_speed=design.k_aw_speed, V_max=design.V_max, I_max=design.I_max, band=design.band, omega_approach=design.omega_approach, F_contact=design.F_contact, approach_on=design.approach_on, compensate_friction=design.compensate_friction, C=design.C, G=design.G, tau_s=design.tau_s, omega_s=design.omega_s, j=design.j, K_t=design.K_t)
    "The cascade with the design's coefficients"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}})));
  BrakeByWire.Actuators.EMB emb(L_m=design.L_m, R_m=design.R_m, J_m=design.J_m, D_m=design.D_m, N_s=design.N_s, N_p=design.N_p, K_cal=design.K_cal, K_t=design.K_t, x_0=design.x_0, sigma_0=design.sigma_0, sigma_1=design.sigma_1, sigma_2=design.sigma_2, omega_s=design.omega_s, j=design.j, C=design.C, G=design.G, tau_s=design.tau_s)
    "The actuator with the design's physical parameters"
    annotation (Placement(transformation(extent={{40,-20},{80,20}})));
  BrakeByWire.Interfaces.RealOutput F_cl(unit="N") "Clamp force"
    annotation (Placement(transformation(extent={{100,75},{120,95}})));
  BrakeByWire.Interfaces.RealOutput P_usage(unit="W") "Power used (the paper's)"
    annotation (Placement(transformation(extent={{100,53},{120,73}})));
  BrakeByWire.Interfaces.RealOutput E_usage(unit="J") "Energy used, the integral of P_usage"
    annotation (Placement(transformation(extent={{100,31},{120,51}})));
  BrakeByWire.Interfaces.RealOutput I_m(unit="A") "Motor current"
    annotation (Placement(transformation(extent={{100,9},{120,29}})));
  BrakeByWire.Interfaces.RealOutput omega_m(unit="rad/s") "Motor speed"
    annotation (Placement(transformation(extent={{100,-13},{120,7}})));
  BrakeByWire.Interfaces.RealOutput V_in(unit="V") "Motor voltage the controller applies"
    annotation (Placement(transformation(extent={{100,-35},{120,-15}})));
  BrakeByWire.Interfaces.RealOutput F_ref(unit="N") "Clamp-force reference"
    annotation (Placement(transformation(extent={{100,-57},{120,-37}})));
equation
  connect(reference.F_ref, sampleReference.u) annotation (Line(points={{-69,60},{-62,60}}, color={0,0,127}));
  connect(sampleReference.y, controller.F_ref) annotation (Line(points={{-39,60},{-31.5,60},{-31.5,16},{-24,16}}, color={0,0,127}));
  connect(emb.F_cl, sample_F_cl.u) annotation (Line(points={{82,12},{88,12},{88,-84},{-68,-84},{-68,20},{-62,20}}, color={0,0,127}));
  connect(sample_F_cl.y, controller.F_cl) annotation (Line(points={{-39,20},{-31.5,20},{-31.5,6},{-24,6}}, color={0,0,127}));
  connect(emb.omega_m, sample_omega_m.u) annotation (Line(points={{82,-12},{90,-12},{90,-88},{-70,-88},{-70,-20},{-62,-20}}, color={0,0,127}));
  connect(sample_omega_m.y, controller.omega_m) annotation (Line(points={{-39,-20},{-31.5,-20},{-31.5,-6},{-24,-6}}, color={0,0,127}));
  connect(emb.I_m, sample_I_m.u) annotation (Line(points={{82,-6},{92,-6},{92,-92},{-72,-92},{-72,-60},{-62,-60}}, color={0,0,127}));
  connect(sample_I_m.y, controller.I_m) annotation (Line(points={{-39,-60},{-31.5,-60},{-31.5,-16},{-24,-16}}, color={0,0,127}));
  connect(controller.V_in, emb.V_in) annotation (Line(points={{22,-12},{32,-12},{32,0},{36,0}}, color={0,0,127}));
  connect(emb.F_cl, F_cl) annotation (Line(points={{82,12},{96,12},{96,85},{110,85}}, color={0,0,127}));
  connect(emb.P_usage, P_usage) annotation (Line(points={{82,6},{96,6},{96,63},{110,63}}, color={0,0,127}));
  connect(emb.E_usage, E_usage) annotation (Line(points={{82,0},{96,0},{96,41},{110,41}}, color={0,0,127}));
  connect(emb.I_m, I_m) annotation (Line(points={{82,-6},{96,-6},{96,19},{110,19}}, color={0,0,127}));
  connect(emb.omega_m, omega_m) annotation (Line(points={{82,-12},{96,-12},{96,-3},{110,-3}}, color={0,0,127}));
  connect(controller.V_in, V_in) annotation (Line(points={{22,-12},{69,-12},{69,-25},{110,-25}}, color={0,0,127}));
  connect(reference.F_ref, F_ref) annotation (Line(points={{-69,60},{20.5,60},{20.5,-47},{110,-47}}, color={0,0,127}));
  annotation (experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=5e-5),
    Icon(graphics={Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255})}),
    Documentation(info="<html>
<p>The paper's EMB experiment (Figures 8-9, Tables 2-3): <code>Actuators.EMB</code> under
<code>Control.MotorController</code> (force, speed and current loops with their limits of 42 V and 25 A and
anti-windup, the LuGre friction feed-forward, and the clearance approach at a fixed pad speed until first
contact), following <code>Control.ForceReference</code>.</p>
<p>Set <code>rate = 0</code> (default) for the 10 kN step at t = 0, <code>rate = 10e3</code> for the paper's
10 kN/s ramp; <code>F_target</code> is the final force. <code>design</code> is the parameter set: a record of
<code>ClosedLoop.Designs</code> (default <code>Designs.EMBInitial()</code>, Table 1's initial set; e.g.
<code>design = BrakeByWire.ClosedLoop.Designs.EMBPaperNL()</code> for the paper's nonlinear-model optimum).
The experiment annotation runs 2 s with an output interval of one control sample (50 us).</p>
<p>The controller samples at 20 kHz; the <code>Sampler</code> blocks hold the reference and the measurements
over each sample, so the commands are held too, as in <code>orchestrator.loop.fastloop</code>. Built by
<code>make fmus</code> as <code>fmus/EMBClosedLoop.fmu</code>; <code>make closed-loops</code> compares its step and
ramp with <code>fastloop.run</code> for every set (energy, peak power, settling time, overshoot).</p>
</html>"));
end EMBClosedLoop;
