within BrakeByWire.ClosedLoop.Designs;
record EHBPaperNL "EHB, the paper's optimum with the nonlinear model, with the cascade designed for it"
  extends BrakeByWire.ClosedLoop.BaseClasses.EHBDesign(
    V_cyl=7.93e-05,
    S_b=2.16e-07,
    S_p=0.0037,
    m_p=1.25,
    K_cal=36900000.0,
    S_d=4e-07,
    P_in=10000000.0,
    C_d=0.62,
    rho=850.0,
    beta_hf=1400000000.0,
    b_p=2000.0,
    x_0=0.00015,
    dp_smooth=1000.0,
    Ts=5e-05,
    A_force={{0.9928508956884765, -0.002370018954026858, -9.329208334676563e-12, 0.0}, {0.0025042902934379026, 0.9999970217463459, -1.1723428947211423e-14, 0.0}, {2.3446857894422834e-14, 1.8725323530196507e-11, 1.0, 0.0}, {0.0, 0.0, 0.0, 0.0}},
    B_force={0.0006260725733594757, 7.867459988320741e-07, 7.366047651088261e-18, 0.0},
    C_force={1.90383810629268e-07, 0.00011906501365810114, 3711.789504107722, 0.0},
    D_force=3.9695250528025417e-10,
    k_aw_force=27961.398675039225,
    deadband=100.0);
  annotation (Documentation(info="<html><p>EHB with the paper's optimum with the nonlinear model (<code>paper_nl</code>) and its controllers as <code>orchestrator.control</code> designs and discretizes them at the control rate. Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>); do not edit.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,220}, fillPattern=FillPattern.Solid),
                   Text(extent={{-150,110},{150,70}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-90,40},{90,-40}}, textString="EHB paper_nl", lineColor={0,0,0})}));
end EHBPaperNL;
