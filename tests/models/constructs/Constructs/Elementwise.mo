within Constructs;
model Elementwise "Elementwise operators between arrays and scalars (MLS 10.6): x(t) = exp(-t) {1, 2}"
  Real x[2](start = {1, 2}, each fixed = true) "States [1]";
  Real p[2] = {2, 3} .^ 2 "Elementwise power of a literal array: {4, 9}";
  Real s[2] = 2 .+ x "Scalar plus array: 2 + x";
  Real q[2] = x ./ 4 "Array divided elementwise by a scalar: x / 4";
  Real r[2] = 1 ./ p "Scalar divided elementwise by an array: {1/4, 1/9}";
  Real m[2] = x .* p .- 1 "Elementwise product and difference: x p - 1";
equation
  der(x) = -x;
  annotation(experiment(StopTime = 1));
end Elementwise;
