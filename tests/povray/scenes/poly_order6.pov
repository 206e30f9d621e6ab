// poly_order6: a poly of order 6 (84 coefficients: x^6 + y^6 + z^6 - 3 x^2 y^2 z^2 - 0.5)
// intersected with a sphere, beside a cubic (the monkey saddle y = x^3 - 3 x z^2) cut by a box:
// high-order root isolation, spans of unbounded polys in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.25, 0.25, 0.3> }
intersection {
    poly { 6, <1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -0.5> }
    sphere { 0, 1.15 }
    pigment { color rgb <0.8, 0.8, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.4 }
    rotate <20, 30, 0>
    translate x * -1.3
}
intersection {
    cubic { <-1, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0> }
    box { -1, 1 }
    pigment { color rgb <0.4, 0.8, 0.6> }
    finish { ambient 0.1 diffuse 0.7 phong 0.4 }
    scale 0.9
    rotate <-10, 20, 0>
    translate x * 1.4
}
