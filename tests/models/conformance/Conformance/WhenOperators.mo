within Conformance;
model WhenOperators "elsewhen, edge, change, initial(), terminal(), Boolean and Integer variables, event iteration"
  Real x(start = 0, fixed = true) "Time as a state: x = t";
  Boolean late "x > 0.5";
  discrete Real t_late(start = -1, fixed = true) "When late became true (0.5)";
  discrete Real marker(start = 0, fixed = true) "10 from initialization, 20 from x = 0.25";
  discrete Integer count(start = 0, fixed = true) "1 from x = 0.75";
  discrete Integer changes(start = 0, fixed = true) "Changes of count, seen one event step later";
  discrete Real x_end(start = 0, fixed = true) "x at terminal()";
equation
  der(x) = 1;
  late = x > 0.5;
  when edge(late) then
    t_late = time;
  end when;
  when initial() then
    marker = 10;
  elsewhen x > 0.25 then
    marker = 20;
  end when;
  when x > 0.75 then
    count = pre(count) + 1;
  end when;
  when change(count) then
    changes = pre(changes) + 1;
  end when;
  when terminal() then
    x_end = x;
  end when;
  annotation(experiment(StartTime=0, StopTime=1, Tolerance=1e-8, Interval=0.01));
end WhenOperators;
