within;
package Conformance "Small standard Modelica models, each with an analytic answer, that hold the embedded FMU back end to what the Modelica says"
  annotation(Documentation(info="<html><p>One model per construct: the supported ones are simulated in Model Exchange and Co-Simulation and compared with their analytic solution by tests/compiler/test_conformance.py; the refused ones are checked for the message and the position of the refusal.</p></html>"));
end Conformance;
