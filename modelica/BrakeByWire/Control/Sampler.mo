within BrakeByWire.Control;
block Sampler "Zero-order hold at the control samples: y = u(t_k) over [t_k, t_(k+1))"
  parameter BrakeByWire.Units.Time Ts(min=0) = 5e-5 "Sample period (the control rate's inverse)";
  BrakeByWire.Interfaces.RealInput u "Continuous signal (a measurement or the reference)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealOutput y "Value of u at the last sample"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  discrete Boolean tick(start=false, fixed=true) "Changes at every sample instant";
equation
  assert(Ts > 0, "Sampler: the sample period Ts must be positive");
  // The hold reads u at the sample instant. It is triggered by the tick (becoming true, then false at
  // the next sample), the same event instant as the controllers' when sample(Ts, Ts), because a
  // when sample(...) body of the embedded back end reads time-varying values only through pre()
  // (modelica_compiler/discrete.py).
  when sample(Ts, Ts) then
    tick = not pre(tick);
  end when;
  when initial() then
    y = u;
  elsewhen tick then
    y = u;
  elsewhen not tick then
    y = u;
  end when;
  annotation (Documentation(info="<html>
<p>What a co-simulation master does with a controller's inputs, inside one model: the controller blocks
(<code>SampledStateSpace</code>, <code>ClearanceApproach</code>) read their inputs held over each sample period,
as <code>orchestrator.loop.fastloop</code> and the controller FMUs in <code>orchestrator.loop.fmu_loop</code> do.
The hold ticks on the controllers' own clock <code>sample(Ts, Ts)</code>, so at <code>t_k</code> the controllers'
state updates read the values held over <code>[t_(k-1), t_k)</code> (through <code>pre</code>) and their outputs the
new ones; at <code>t = 0</code> the output is the input's initial value.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Line(points={{-80,-60},{-40,-60},{-40,-10},{0,-10},{0,30},{40,30},{40,60},{80,60}}, color={0,0,127}),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="Ts=%Ts", lineColor={0,0,0})}));
end Sampler;
