within Constructs;
model RefusedRedeclareBinding "A component redeclaration with a binding: rumoca 0.10.2 keeps the old one (x would be 2, not 4)"
  model A
    replaceable Real x = 2.0;
  end A;
  extends A(redeclare Real x = 4.0);
end RefusedRedeclareBinding;
