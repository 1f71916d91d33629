within Constructs;
model RefusedConstrainingModifier "A modification on a constraining clause: rumoca 0.10.2 drops it (x would be 1, not 2)"
  class A
    Real x;
  end A;
  class B
    Real x = 1.0;
  end B;
  replaceable B b constrainedby A(x = 2.0);
end RefusedConstrainingModifier;
