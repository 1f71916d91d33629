within BrakeByWire.Control;
block ValveLogic "EHB valve logic of Fig. 5: u_b = u, u_d = 1 - u, both closed while the force error is inside the dead band"
  parameter BrakeByWire.Units.Force deadband(min=0) = 100 "Both valves close while |e| is below this";
  BrakeByWire.Interfaces.RealInput e(unit="N") "Force error F_ref - F_cl"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput u(unit="1") "Limited controller output, the build valve's duty ratio"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.RealOutput u_b(unit="1") "Build-valve duty ratio"
    annotation (Placement(transformation(extent={{100,50},{120,70}})));
  BrakeByWire.Interfaces.RealOutput u_d(unit="1") "Dump-valve duty ratio"
    annotation (Placement(transformation(extent={{100,-70},{120,-50}})));
equation
  assert(deadband >= 0, "ValveLogic: the dead band must be zero or positive");
  u_b = noEvent(if abs(e) < deadband then 0 else u);
  u_d = noEvent(if abs(e) < deadband then 0 else 1 - u);
  annotation (Documentation(info="<html><p>The valves of <code>orchestrator.control.steps.ehb_step</code>: the build valve
follows the controller, the dump valve its complement; inside the dead band both are closed.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="u_b u_d", lineColor={0,0,127}),
                   Text(extent={{-100,150},{100,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="deadband=%deadband", lineColor={0,0,0})}));
end ValveLogic;
