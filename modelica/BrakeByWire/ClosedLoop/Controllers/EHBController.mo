within BrakeByWire.ClosedLoop.Controllers;
block EHBController "EHBController with the EHB's cascade designed for Table 1's initial set"
  extends BrakeByWire.Control.EHBController(
    Ts=5e-05,
    A_force={{0.9928508956884765, -0.002370018954026858, -9.329208334676563e-12, 0.0}, {0.0025042902934379026, 0.9999970217463459, -1.1723428947211423e-14, 0.0}, {2.3446857894422834e-14, 1.8725323530196507e-11, 1.0, 0.0}, {0.0, 0.0, 0.0, 0.0}},
    B_force={0.0006260725733594757, 7.867459988320741e-07, 7.366047651088261e-18, 0.0},
    C_force={4.6634416369154765e-08, 2.7550687559154663e-05, 3829.6128793417975, 0.0},
    D_force=1.4277058604476363e-10,
    k_aw_force=38701.10677136377,
    deadband=100.0);
  annotation (Documentation(info="<html><p>The controller FMU of <code>make fmus</code> for the EHB: <code>BrakeByWire.Control.EHBController</code> whose defaults are the designed coefficients of Table 1's initial set (record <code>Designs.EHBInitial</code>). Other sets: set the parameters from that set's record or from its SSP parameter file (<code>make ssp</code>). Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>); do not edit.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,220}, fillPattern=FillPattern.Solid),
                   Text(extent={{-150,110},{150,70}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-90,40},{90,-40}}, textString="EHB controller", lineColor={0,0,0})}));
end EHBController;
