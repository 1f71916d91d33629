within;
package ClosureLib "Building one class reads only the classes it uses (tests/compiler/test_closure.py)"
  annotation(Documentation(info = "<html><p>Used builds only Used.Model; the package Broken holds
constructs the embedded back end cannot read, which must not stop that build.</p></html>"));
end ClosureLib;
