within BrakeByWire.BondGraph.Nonlinear;
model TurbulentOrifice "Modulated turbulent orifice (R element): Q = C_d S u sign(dp) sqrt(2|dp|/rho), smooth near dp = 0"
  extends BrakeByWire.Interfaces.OnePort;
  parameter BrakeByWire.Units.DimensionlessRatio C_d(min=0) = 0.62 "Discharge coefficient";
  parameter BrakeByWire.Units.Area S(min=0) "Flow area when fully open";
  parameter BrakeByWire.Units.Density rho(min=0) = 850 "Fluid density";
  parameter BrakeByWire.Units.Pressure dp_smooth(min=0) = 1e3 "Pressure drop below which the law turns linear (numerical choice, 1e-4 of the MPa operating range)";
  BrakeByWire.Interfaces.RealInput u(unit="1", min=0, max=1) "Valve opening (duty ratio, 0 closed .. 1 fully open)"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=-90, origin={0,100})));
  BrakeByWire.Units.Pressure dp "Pressure drop across the orifice (the port effort)";
  BrakeByWire.Units.VolumeFlowRate Q "Volume flow through the orifice (the port flow)";
  BrakeByWire.Units.Power lossPower "Dissipated power (Eq 25a/25b)";
equation
  dp = e;
  Q = f;
  // dp/(dp^2 + dp_smooth^2)^(1/4) equals sign(dp)*sqrt(|dp|) for |dp| >> dp_smooth and is
  // smooth through zero, so the flow can reverse without an infinite derivative (errata, Eq 1).
  Q = C_d*S*u*sqrt(2/rho)*dp/(dp^2 + dp_smooth^2)^0.25;
  lossPower = dp*Q;
  annotation (Documentation(info="<html>
<p>The build and dump valves of Eq 1. As printed, Eq 1 takes sqrt(P_in - P_cyl), which cannot reverse;
this element uses the regularized law <code>Q = C_d S u sqrt(2/rho) dp / (dp^2 + dp_smooth^2)^(1/4)</code>.
The dissipated power <code>dp*Q</code> is the valve loss of Eqs 25a and 25b.</p></html>"),
    Icon(graphics={Text(extent={{-60,45},{60,-25}}, textString="MR", lineColor={0,0,0}),
                   Polygon(points={{-30,-22},{30,-42},{30,-22},{-30,-42},{-30,-22}}, lineColor={0,0,0}),
                   Text(extent={{-100,-45},{100,-72}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-100,-72},{100,-100}}, textString="S=%S", lineColor={0,0,0})}));
end TurbulentOrifice;
