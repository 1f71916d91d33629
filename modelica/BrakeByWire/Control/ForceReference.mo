within BrakeByWire.Control;
block ForceReference "Clamp-force reference of the closed-loop scenarios: a step to F_target at t = 0, or a ramp at rate saturating there"
  parameter BrakeByWire.Units.Force F_target = 10e3 "Final clamp force";
  parameter BrakeByWire.Units.ForceRate rate(min=0) = 0 "Ramp rate (0: a step to F_target at t = 0)";
  BrakeByWire.Interfaces.RealOutput F_ref(unit="N") "Clamp-force reference"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
equation
  assert(rate >= 0, "ForceReference: the ramp rate must be zero (a step) or positive");
  F_ref = if rate > 0 then min(rate*time, F_target) else F_target;
  annotation (Documentation(info="<html>
<p><code>orchestrator.physics.scenarios.Scenario.reference</code> as a block (<code>rate = 0</code> for the step, whose
rate there is infinite): the signal source of the closed loops exported as SSP.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Line(points={{-80,-60},{0,40},{80,40}}, color={0,0,127}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="F_target=%F_target", lineColor={0,0,0})}));
end ForceReference;
