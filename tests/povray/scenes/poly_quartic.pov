// poly_quartic: a torus written as a quartic (35 coefficients, R = 1, r = 0.4) tilted so rays
// graze the inner rim, and the same torus as poly { 4, ... }: the polynomial along the ray and
// its real-root isolation against POV-Ray's solver.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
quartic {
    <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.32, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1.68, 0, 0, 0, 0, 1, 0, -2.32, 0, 0.7056>
    sturm
    pigment { color rgb <0.9, 0.5, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 60 }
    rotate <-50, 0, 15>
    translate <-0.8, 0.3, 0>
}
poly {
    4, <1, 0, 0, 0, 2, 0, 0, 2, 0, -2.32, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 0, 1.68, 0, 0, 0, 0, 1, 0, -2.32, 0, 0.7056>
    pigment { color rgb <0.3, 0.6, 0.95> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 60 }
    scale 0.6
    rotate <70, 30, 0>
    translate <1.3, -0.6, 0>
}
