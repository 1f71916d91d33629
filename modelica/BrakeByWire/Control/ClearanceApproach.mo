within BrakeByWire.Control;
block ClearanceApproach "Closes the pad clearance at a fixed speed; the force loop takes over at first contact"
  parameter BrakeByWire.Units.Time Ts(min=0) = 5e-5 "Sample period";
  parameter BrakeByWire.Units.Force F_contact = 1 "Clamp force that counts as first contact";
  parameter BrakeByWire.Units.DimensionlessRatio enabled = 1 "1: close the clearance first; 0: no clearance, the pads touch from the start";
  BrakeByWire.Interfaces.RealInput F_ref(unit="N") "Clamp-force reference"
    annotation (Placement(transformation(extent={{-140,40},{-100,80}})));
  BrakeByWire.Interfaces.RealInput F_cl(unit="N") "Measured clamp force"
    annotation (Placement(transformation(extent={{-140,-80},{-100,-40}})));
  BrakeByWire.Interfaces.BooleanOutput active "True until the first contact while more force is asked for"
    annotation (Placement(transformation(extent={{100,-10},{120,10}})));
  discrete Boolean touched_before(start=false, fixed=true) "Contact seen at an earlier sample";
  Boolean touched "Contact seen up to now";
equation
  assert(Ts > 0, "ClearanceApproach: the sample period Ts must be positive");
  touched = touched_before or F_cl > F_contact;
  active = enabled > 0.5 and not touched and F_ref > 0;
  when sample(Ts, Ts) then
    touched_before = pre(touched);
  end when;
  annotation (Documentation(info="<html>
<p><code>orchestrator.control.discrete.ClearanceApproach</code>: the pads touch at the first sample with
<code>F_cl &gt; F_contact</code>; until then, while <code>F_ref &gt; 0</code>, the speed reference is the approach speed and
the force controller is held at rest. The decision of a sample is remembered at the next one.</p></html>"),
    Icon(graphics={Rectangle(extent={{-100,100},{100,-100}}, lineColor={0,0,127}, fillColor={255,255,255}, fillPattern=FillPattern.Solid),
                   Text(extent={{-90,40},{90,-40}}, textString="x_0"),
                   Text(extent={{-150,150},{150,110}}, textString="%name", lineColor={0,0,255}),
                   Text(extent={{-150,-110},{150,-150}}, textString="F_contact=%F_contact", lineColor={0,0,0})}));
end ClearanceApproach;
