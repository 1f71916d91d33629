within BrakeByWire.BondGraph;
package Nonlinear "Nonlinear elements of the actuators: orifice, contact stiffness, LuGre friction, wedge"
  annotation (Documentation(info="<html><p>The nonlinear bond-graph elements of Eqs 1, 2, 8, 9 and 10 of the paper.</p></html>"),
    Icon(graphics={Text(extent={{-80,60},{80,-60}}, textString="NL")}));
end Nonlinear;
