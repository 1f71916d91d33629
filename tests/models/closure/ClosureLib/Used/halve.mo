within ClosureLib.Used;
function halve "Half of its input"
  input Real u "Value";
  output Real y "Half of u";
algorithm
  y := u / 2;
end halve;
