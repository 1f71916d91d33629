within ClosureLib.Broken;
model Unparsable "Not Modelica: rumoca refuses to load any library holding it"
  Real x
equation
  x = 1 ;;
end Unparsable;
