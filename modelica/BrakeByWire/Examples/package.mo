within BrakeByWire;
package Examples "Open-loop tests of the actuators and a braking manoeuvre"
  annotation (Documentation(info="<html><p>Each example is simulated by the tests with rumoca's simulator and compared with the
Python reference model (orchestrator.physics.reference).</p></html>"),
    Icon(graphics={Polygon(points={{-40,60},{60,0},{-40,-60},{-40,60}}, lineColor={0,0,0}, fillColor={0,160,0}, fillPattern=FillPattern.Solid)}));
end Examples;
