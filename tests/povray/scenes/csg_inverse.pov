// csg_inverse: `inverse` swaps inside and outside. Left: intersection { box sphere inverse },
// which must look exactly like the difference { box sphere } on the right. Checks inverse
// inside CSG, including the reversed normal of the inverted sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare Cube = box { <-0.7, -0.7, -0.7>, <0.7, 0.7, 0.7> }
#declare Ball = sphere { <0.4, 0.4, -0.4>, 0.7 }
intersection {
    object { Cube }
    object { Ball inverse }
    rotate 20 * y
    translate -1.1 * x
    pigment { color rgb <0.4, 0.85, 0.5> }
}
difference {
    object { Cube }
    object { Ball }
    rotate 20 * y
    translate 1.1 * x
    pigment { color rgb <0.4, 0.85, 0.5> }
}
