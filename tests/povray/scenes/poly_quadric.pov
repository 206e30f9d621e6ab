// poly_quadric: quadrics (an ellipsoid, a hyperboloid of one sheet cut by a box, a paraboloid
// cut by a sphere) and superellipsoids (a rounded box and a pinched star).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
background { color rgb <0.2, 0.22, 0.3> }
quadric {
    <1, 2.5, 1>, <0, 0, 0>, <0, 0, 0>, -0.64
    pigment { color rgb <0.9, 0.3, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    translate <-2.2, 0.6, 0>
}
intersection {
    quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.2 }
    box { -0.8, 0.8 }
    pigment { color rgb <0.3, 0.8, 0.4> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    rotate x * -20
    translate <0, 0.8, 0>
}
intersection {
    quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 }
    sphere { <0, 0.6, 0>, 0.7 }
    pigment { color rgb <0.3, 0.5, 0.9> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    translate <2.2, 0.2, 0>
}
superellipsoid {
    <0.25, 0.25>
    pigment { color rgb <0.9, 0.8, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    scale 0.6
    rotate <30, 40, 0>
    translate <-1.1, -1.2, 0>
}
superellipsoid {
    <2.5, 0.6>
    pigment { color rgb <0.8, 0.5, 0.9> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    scale 0.7
    rotate <-20, 20, 0>
    translate <1.1, -1.2, 0>
}
