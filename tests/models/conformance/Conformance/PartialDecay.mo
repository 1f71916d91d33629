within Conformance;
partial model PartialDecay "A partial class, incomplete by declaration"
  Real x(start = 1, fixed = true) "State";
end PartialDecay;
