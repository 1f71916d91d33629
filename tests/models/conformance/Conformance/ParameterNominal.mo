within Conformance;
model ParameterNominal "A nominal value given by a parameter expression"
  parameter Real scale = 1e-3 "Typical size of x";
  Real x(start = 1, fixed = true, nominal = scale) "State";
equation
  der(x) = -x;
end ParameterNominal;
