// iso_box_closed: f_rounded_box and f_superellipsoid, a closed container that cuts the solid
// (the flat container faces show where the function is inside), and a union of two.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.3, 0.3, 0.35> }
isosurface {
    function { f_rounded_box(x, y, z, 0.25, 0.8, 0.8, 0.8) }
    contained_by { box { <-0.9, -0.9, -0.9>, <0.9, 0.6, 0.9> } }
    max_gradient 1.5
    accuracy 0.0001
    pigment { color rgb <0.9, 0.4, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.4 }
    rotate y * 25
    translate x * -1.1
}
isosurface {
    function { f_superellipsoid(x, y, z, 0.3, 0.6) }
    contained_by { box { -1.1, 1.1 } }
    max_gradient 5
    accuracy 0.0001
    pigment { color rgb <0.3, 0.5, 0.9> }
    finish { ambient 0.1 diffuse 0.7 phong 0.4 }
    scale 0.8
    rotate <20, -30, 0>
    translate x * 1.1
}
