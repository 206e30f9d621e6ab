// iso_torus_wave: an isosurface from functions.inc (f_torus plus a sine ripple) in a box
// container, max_gradient generous enough for POV-Ray to be right: the certified root
// isolation against POV-Ray's bisection.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
isosurface {
    function { f_torus(x, y, z, 1, 0.35) + 0.15 * sin(8 * x) * sin(8 * z) }
    contained_by { box { <-1.6, -0.8, -1.6>, <1.6, 0.8, 1.6> } }
    max_gradient 3
    accuracy 0.0001
    pigment { color rgb <0.9, 0.6, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    rotate <-20, 0, 10>
}
