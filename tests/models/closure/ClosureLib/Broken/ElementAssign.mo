within ClosureLib.Broken;
model ElementAssign "An algorithm assigning an array element, before issue 25 a traceback for every class"
  Real x[2];
algorithm
  x[1] := time;
  x[2] := 2 * time;
end ElementAssign;
