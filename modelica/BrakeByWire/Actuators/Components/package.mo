within BrakeByWire.Actuators;
package Components "Sub-models shared by the actuators"
  annotation (Documentation(info="<html><p>Bond-graph sub-models that more than one actuator uses.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, pattern=LinePattern.Dash)}));
end Components;
