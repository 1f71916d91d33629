within BrakeByWire.ClosedLoop;
package BaseClasses "The fields of a design record, one record per actuator (generated)"
  annotation (Documentation(info="<html><p>Written by <code>python -m orchestrator.fmi.records</code>
(<code>make records</code>) from <code>orchestrator.physics.parameters</code> and
<code>orchestrator.fmi.controllers</code>.</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,0}, pattern=LinePattern.Dash)}));
end BaseClasses;
