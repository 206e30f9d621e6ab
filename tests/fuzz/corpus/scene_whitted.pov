#version 3.7;
#include "colors.inc"
global_settings { max_trace_level 5 assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 40 right x*4/3 }
light_source { <5, 10, -5> color White }
background { rgb <0.1, 0.1, 0.2> }
plane { y, 0 pigment { checker color Red color Blue scale 0.5 } }
sphere { <-1, 1, 0>, 1 texture { pigment { color rgbf <1,1,1,0.9> } finish { reflection 0.1 phong 1 } } interior { ior 1.5 } }
sphere { <1.2, 0.7, 0.5> 0.7 pigment { rgb 0.8 } finish { reflection { 0.2, 1 fresnel on } metallic } }
