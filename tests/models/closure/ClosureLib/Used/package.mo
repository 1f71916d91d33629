within ClosureLib;
package Used "Classes that Used.Model uses"
  constant Real k = 2 "Rate of decay [1/s]";
end Used;
