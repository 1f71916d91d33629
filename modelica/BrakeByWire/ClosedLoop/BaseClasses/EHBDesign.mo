within BrakeByWire.ClosedLoop.BaseClasses;
record EHBDesign "One EHB design: the physical parameters and the controller designed for them"
  parameter Real V_cyl(unit="m3") "Cylinder fluid volume" annotation (Dialog(group="Plant"));
  parameter Real S_b(unit="m2") "Build valve area when fully open" annotation (Dialog(group="Plant"));
  parameter Real S_p(unit="m2") "Piston area" annotation (Dialog(group="Plant"));
  parameter Real m_p(unit="kg") "Piston and pad mass" annotation (Dialog(group="Plant"));
  parameter Real K_cal(unit="N/m") "Caliper stiffness" annotation (Dialog(group="Plant"));
  parameter Real S_d(unit="m2") "Dump valve area when fully open" annotation (Dialog(group="Plant"));
  parameter Real P_in(unit="Pa") "Supply (master cylinder / accumulator) pressure" annotation (Dialog(group="Plant"));
  parameter Real C_d(unit="1") "Valve discharge coefficient" annotation (Dialog(group="Plant"));
  parameter Real rho(unit="kg/m3") "Brake fluid density" annotation (Dialog(group="Plant"));
  parameter Real beta_hf(unit="Pa") "Bulk modulus of the brake fluid" annotation (Dialog(group="Plant"));
  parameter Real b_p(unit="N.s/m") "Pad damping" annotation (Dialog(group="Plant"));
  parameter Real x_0(unit="m") "Caliper clearance" annotation (Dialog(group="Plant"));
  parameter Real dp_smooth(unit="Pa") "Pressure drop below which the orifice law turns linear" annotation (Dialog(group="Plant"));
  parameter Real Ts(unit="s") "Sample period of the controllers (the control rate's inverse)" annotation (Dialog(group="Controller"));
  parameter Real[4, 4] A_force "Force controller: state matrix" annotation (Dialog(group="Controller"));
  parameter Real[4] B_force "Force controller: input matrix (a column)" annotation (Dialog(group="Controller"));
  parameter Real[4] C_force "Force controller: output matrix (a row)" annotation (Dialog(group="Controller"));
  parameter Real D_force(unit="1/N") "Force controller: feed-through" annotation (Dialog(group="Controller"));
  parameter Real k_aw_force(unit="N") "Force controller: anti-windup gain" annotation (Dialog(group="Controller"));
  parameter Real deadband(unit="N") "Both valves close while |F_ref - F_cl| is below this" annotation (Dialog(group="Controller"));
  annotation (Documentation(info="<html><p>The fields of one EHB design: the plant's parameters
(<code>orchestrator.physics.parameters</code>) and the parameters of <code>BrakeByWire.Control.EHBController</code>
(<code>orchestrator.fmi.controllers.controller_values</code>), the matrices padded with zeros to the block's
orders. The sets are the records of <code>ClosedLoop.Designs</code>. Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>); do not edit.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,60},{100,-60}}, lineColor={0,0,0}, fillColor={255,255,220}, fillPattern=FillPattern.Solid),
                   Text(extent={{-150,110},{150,70}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-90,40},{90,-40}}, textString="EHB design", lineColor={0,0,0})}));
end EHBDesign;
