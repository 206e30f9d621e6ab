// fractal_patterns: mandel and julia (ambient only): mandel 30 (exterior iterations, interior
// 1), julia with interior 1 (the orbit's smallest |z|), mandel with exponent 3 and exterior 6
// (|z| at escape, scaled), julia with exterior 2 and interior 2 (real parts), each over a
// colour map with a sharp step.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 25 }
#declare Flat = finish { ambient 1 diffuse 0 }
#declare M = color_map { [0 rgb 0] [0.2 rgb <1, 0, 0>] [0.4 rgb <1, 1, 0>] [1 rgb 1] }
box { <-2, -1.5, 0>, <0, 0, 0.1> pigment { mandel 30 color_map { M } scale 0.7 translate <-1.3, -0.75, 0> } finish { Flat } }
box { <0, -1.5, 0>, <2, 0, 0.1> pigment { julia <0.353, 0.288>, 30 interior 1, 1 color_map { M } scale 0.6 translate <1, -0.75, 0> } finish { Flat } }
box { <-2, 0, 0>, <0, 1.5, 0.1> pigment { mandel 20 exponent 3 exterior 6, 0.2 color_map { M } scale 0.6 translate <-1, 0.75, 0> } finish { Flat } }
box { <0, 0, 0>, <2, 1.5, 0.1> pigment { julia <-0.5, 0.5>, 40 exterior 2, 0.5 interior 2, 0.8 color_map { M } scale 0.6 translate <1, 0.75, 0> } finish { Flat } }
