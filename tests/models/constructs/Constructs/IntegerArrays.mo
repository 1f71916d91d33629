within Constructs;
model IntegerArrays "Integer and Boolean unknowns and arrays computed by explicit equations"
  parameter Integer n = 3 "Array size";
  Integer k[n] = {i * i for i in 1:n} "Squares: {1, 4, 9}";
  Integer total = sum(k) "14";
  Integer c[1, 3] = [1, 2, 3] "A row matrix";
  Boolean late = time > 0.5 "After t = 0.5 s";
  Integer phase = if late then 2 else 1 "1 until t = 0.5 s, then 2";
  Integer m[2] = phase * {1, 10} "{phase, 10 phase}";
  Real y = total + m[2] + c[1, 3] "14 + 10 phase + 3";
  annotation(experiment(StopTime = 1));
end IntegerArrays;
