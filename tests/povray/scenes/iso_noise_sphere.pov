// iso_noise_sphere: f_sphere displaced by f_noise3d in a sphere container, threshold and an
// open container (the cut shows the inside), transformed: noise's interval extension (the
// Lipschitz bound) and the container surface.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0, 0> angle 40 }
light_source { <-3, 5, -4> color rgb 1 }
light_source { <4, 2, -3> color rgb 0.4 }
background { color rgb <0.1, 0.15, 0.25> }
isosurface {
    function { f_sphere(x, y, z, 1) - 0.4 * f_noise3d(3 * x, 3 * y, 3 * z) }
    contained_by { sphere { <0, 0, 0>, 1.05 } }
    threshold -0.1
    max_gradient 4
    accuracy 0.0001
    pigment { color rgb <0.4, 0.8, 0.5> }
    finish { ambient 0.15 diffuse 0.7 specular 0.3 }
    scale <1.2, 1, 1>
    rotate y * 30
}
