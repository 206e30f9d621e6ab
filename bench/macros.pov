// A macro-heavy parse: Calls calls of shapes.inc's Round_Box (a macro of POV-Ray's own include
// files, building a union of spheres, cylinders and boxes) in a #for loop, each declared.
//   bench/parse_bench.sh build/release 3 bench/macros.pov Calls=100000
#version 3.7;
#include "shapes.inc"
#ifndef (Calls) #declare Calls = 100000; #end
#for (I, 1, Calls)
  #declare B = Round_Box(<-1, -1, -1>, <1, 1 + I / Calls, 1>, 0.1, 0)
#end
sphere { 0, 1 }
