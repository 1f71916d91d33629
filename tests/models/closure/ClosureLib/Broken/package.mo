within ClosureLib;
package Broken "Classes no build of Used reads: an algorithm the back end refuses, a file rumoca cannot parse"
end Broken;
