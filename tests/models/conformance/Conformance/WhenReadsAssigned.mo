within Conformance;
model WhenReadsAssigned "A when-equation that reads, at the event, a variable another when-equation assigns"
  Real x(start = 0, fixed = true) "Time as a state";
  discrete Real a(start = 0, fixed = true) "Assigned at x = 0.5";
  discrete Real b(start = 0, fixed = true) "Reads a without pre()";
equation
  der(x) = 1;
  when x > 0.5 then
    a = 1;
  end when;
  when x > 0.5 then
    b = a + 1;
  end when;
end WhenReadsAssigned;
