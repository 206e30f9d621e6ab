// Enough work that a render is still running when the test presses Ctrl-C.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 }
camera { location <0, 1, -4> look_at <0, 0.5, 0> }
light_source { <-4, 6, -5> color rgb 1 }
light_source { <4, 6, -5> color rgb 0.5 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } finish { reflection 0.3 } }
sphere { <-0.8, 0.7, 0>, 0.7 pigment { color rgb 0.9 } finish { reflection 0.9 } }
sphere { <0.8, 0.7, 0>, 0.7 pigment { color rgb 0.9 } finish { reflection 0.9 } }
