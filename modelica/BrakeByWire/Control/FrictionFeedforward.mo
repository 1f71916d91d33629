within BrakeByWire.Control;
block FrictionFeedforward "Current that cancels the steady LuGre friction in the direction the force must move"
  parameter BrakeByWire.Units.Torque C(min=0) = 0.0304 "Coulomb torque at no load, Eq 10d";
  parameter BrakeByWire.Units.TorquePerForce G(min=0) = 1.17e-5 "Growth of the Coulomb and static torques with the clamp force, Eq 10d";
  parameter BrakeByWire.Units.Torque tau_s(min=0) = 0.0379 "Static friction torque at no load";
  parameter BrakeByWire.Units.AngularVelocity omega_s(min=0) = 0.5 "Stribeck speed";
  parameter BrakeByWire.Units.DimensionlessRatio j(min=0) = 2 "Stribeck shape exponent";
  parameter BrakeByWire.Units.ElectricalTorqueConstant K_t(min=0) = 0.0697 "Motor torque constant";
  parameter BrakeByWire.Units.Force band(min=0) = 100 "Force error over which the feed-forward goes from zero to its full value";
  BrakeByWire.Interfaces.RealInput e_F(unit="N") "Force error F_ref - F_cl"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Measured clamp force"
    annotation (Placement(transformation(extent={{-140,-20},{-100,20}})));
  BrakeByWire.Interfaces.RealInput omega(unit="rad/s") "Measured motor speed"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.RealOutput I_ff(unit="A") "Feed-forward current"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  BrakeByWire.Units.Torque load "Load-dependent part of the friction levels, G max(F_cl, 0)";
  BrakeByWire.Units.Torque tau_c "Coulomb level";
  BrakeByWire.Units.Torque tau_static "Static level";
  BrakeByWire.Units.Torque g "Stribeck curve at the measured speed";
  BrakeByWire.Units.DimensionlessRatio direction "e_F / band limited to [-1, 1]";
equation
  assert(K_t > 0, "FrictionFeedforward: the torque constant K_t must be positive");
  assert(omega_s > 0, "FrictionFeedforward: the Stribeck speed omega_s must be positive");
  assert(band > 0, "FrictionFeedforward: the force band must be positive");
  load = G*noEvent(if F_cl > 0 then F_cl else 0);
  tau_c = C + load;
  tau_static = tau_s + load;
  g = tau_c + (tau_static - tau_c)*exp(-noEvent(abs(omega/omega_s))^j);
  direction = noEvent(if e_F/band > 1 then 1 elseif e_F/band < -1 then -1 else e_F/band);
  I_ff = g/K_t*direction;
  annotation (Documentation(info="<html>
<p><code>I_ff = g(omega)/K_t clip(e_F/band, -1, 1)</code> with the Stribeck curve of Eq 10a,
<code>g = tau_c + (tau_s - tau_c) exp(-|omega/omega_s|^j)</code>, both levels grown by <code>G max(F_cl, 0)</code>
(Eq 10d): <code>orchestrator.control.discrete.FrictionFeedforward</code>, operation for operation.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="I_ff"),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="band=%band", lineColor={0,0,0})}));
end FrictionFeedforward;
