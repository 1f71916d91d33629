within BrakeByWire.Control;
block SampledStateSpace "Discrete-time state space with gain anti-windup: u = C x + D e + u_ff, x+ = A x + B (e + k_aw (u_sat - u))"
  parameter Integer n(min=1) = 2 "Order (a maximum: pad a smaller design with zeros)";
  parameter BrakeByWire.Units.Time Ts(min=0) = 5e-5 "Sample period (the control rate's inverse)";
  parameter Real[n, n] A = zeros(n, n) "State matrix of the discretized controller";
  parameter Real[n] B = zeros(n) "Input matrix (a column)";
  parameter Real[n] C = zeros(n) "Output matrix (a row)";
  parameter Real D = 0 "Feed-through";
  parameter Real k_aw = 0 "Anti-windup gain: weight of the excess u_sat - u fed back to the input";
  BrakeByWire.Interfaces.RealInput e "Error (controller input)"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealInput u_ff "Feed-forward added to the output before the limiter"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput u_sat "The limited output (from the limiter), for the anti-windup"
    annotation (Placement(transformation(extent={{-20,-20},{20,20}}, rotation=90, origin={0,-120})));
  BrakeByWire.Interfaces.BooleanInput hold "While true the state is put back to zero at the next sample (the loop at rest)"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.RealOutput u "Controller output C x + D e + u_ff (before the limiter)"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  discrete Real x[n](each start=0, each fixed=true) "Controller state, changed only at the samples";
  Real v "Input of the state update, e + k_aw (u_sat - u)";
  BrakeByWire.Units.DimensionlessRatio keep "0 while hold is true, 1 otherwise";
equation
  assert(Ts > 0, "SampledStateSpace: the sample period Ts must be positive");
  u = C*x + D*e + u_ff;
  v = e + k_aw*(u_sat - u);
  keep = if hold then 0 else 1;
  when sample(Ts, Ts) then
    x = pre(keep)*(A*pre(x) + B*pre(v));
  end when;
  annotation (Documentation(info="<html>
<p>The sampled controller of Fig. 4 (<code>orchestrator.control.discrete.SampledController</code>):
at sample k the output is <code>u_k = C x_k + D e_k + u_ff,k</code>; the limiter gives
<code>u_sat,k</code>; the state moves on to <code>x_(k+1) = A x_k + B (e_k + k_aw (u_sat,k - u_k))</code>,
or to zero when <code>hold</code> was true over the step (the force loop while the clearance is closed).</p>
<p>The update at <code>t_(k+1)</code> reads the left limits of <code>e</code>, <code>u</code>, <code>u_sat</code> and
<code>hold</code>: the values held over <code>[t_k, t_(k+1))</code>. The output is algebraic in <code>e</code> and
<code>u_ff</code>, so it is current as soon as new inputs are set.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,60},{90,-60}}, textString="x+=Ax+Be"),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="Ts=%Ts", lineColor={0,0,0})}));
end SampledStateSpace;
