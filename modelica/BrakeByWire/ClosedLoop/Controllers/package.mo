within BrakeByWire.ClosedLoop;
package Controllers "The controller blocks with each actuator's designed coefficients as defaults (generated; the controller FMUs)"
  annotation (Documentation(info="<html>
<p><code>EMBController</code>, <code>EWBController</code> and <code>EHBController</code> are
<code>Control.MotorController</code> and <code>Control.EHBController</code> whose default parameters are the cascade
designed for the actuator's Table 1 initial set, so a controller FMU used alone controls its actuator without
set-up. Other sets: the parameters of the set's record in <code>Designs</code>, or its SSP parameter file
(<code>make ssp</code> writes <code>results/ssp/&lt;actuator&gt;_&lt;set&gt;_controller.ssv</code>).</p>
<p>Written by <code>python -m orchestrator.fmi.records</code> (<code>make records</code>).</p></html>"),
    Icon(graphics={Rectangle(extent={{-60,60},{60,-60}}, lineColor={0,0,127}), Text(extent={{-50,40},{50,-40}}, textString="z")}));
end Controllers;
