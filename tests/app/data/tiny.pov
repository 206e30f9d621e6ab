// A tiny scene for the command-line tests: one sphere on a checker plane, one light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> angle 40 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.2 } }
sphere { <0, 0.7, 0>, 0.7 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.5 reflection 0.2 } }
