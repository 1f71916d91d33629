within BrakeByWire.ClosedLoop;
model EHBClosedLoop "EHB under its force loop and the valve logic of Fig. 5, following the paper's step or ramp"
  extends BrakeByWire.Icons.Example;
  parameter BrakeByWire.ClosedLoop.BaseClasses.EHBDesign design = BrakeByWire.ClosedLoop.Designs.EHBInitial()
    "Physical parameters and designed controller (a record of ClosedLoop.Designs)" annotation (Dialog(group="Design"));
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
  connect(reference.F_ref, sampleReference.u) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(sampleReference.y, controller.F_ref) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(ehb.F_cl, sample_F_cl.u) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(sample_F_cl.y, controller.F_cl) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(controller.u_b, ehb.u_b) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(controller.u_d, ehb.u_d) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(ehb.F_cl, F_cl) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(ehb.P_usage, P_usage) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(ehb.E_usage, E_usage) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(ehb.P_cyl, P_cyl) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(controller.u_b, u_b) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(controller.u_d, u_d) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  connect(reference.F_ref, F_ref) annotation (Line(points={{0,0},{0,0}}, color={0,0,127}));
  annotation (experiment(StartTime=0, StopTime=2, Tolerance=1e-6, Interval=5e-5),
    Documentation(info="<html>
INFO
</html>"));
end EHBClosedLoop;
