within;
package Constructs "Conformance models of the constructs issue 25 added to the embedded back end (tests/compiler/test_constructs.py)"
  annotation(Documentation(info = "<html><p>Each model has an analytic answer, computed independently in
the test; the Refused* models hold constructs the front end flattens wrongly, which must be refused.</p></html>"));
end Constructs;
