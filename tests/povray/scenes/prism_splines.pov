// prism_splines: the curved splines of prism: quadratic_spline (one control point before
// each sub-profile), cubic_spline (Catmull-Rom, a control point either side) and
// bezier_spline (four points per piece), the cubic one with a hole, and a conic_sweep prism
// turned upside down (its walls lean towards the apex).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -6> look_at <0, 0.2, 0> angle 55 }
light_source { <-5, 8, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { color rgb 0.7 } }
prism { quadratic_spline 0, 0.6, 7,
    <-1, 0>, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>
    translate <-2, 0, 0.8>
    pigment { color rgb <0.9, 0.5, 0.2> }
}
prism { cubic_spline 0, 0.8, 14,
    <-1, 0>, <0, -1>, <1, 0>, <0, 1>, <-1, 0>, <0, -1>, <1, 0>,
    <-0.3, 0>, <0, -0.3>, <0.3, 0>, <0, 0.3>, <-0.3, 0>, <0, -0.3>, <0.3, 0>
    translate <0.2, 0, 0.8>
    pigment { color rgb <0.3, 0.8, 0.4> }
    finish { phong 0.5 }
}
prism { bezier_spline 0, 0.5, 8,
    <0, -1>, <1.5, -1>, <1.5, 1>, <0, 1>,
    <0, 1>, <-1.5, 1>, <-1.5, -1>, <0, -1>
    rotate <0, 30, 0> translate <2.2, 0, 0.5>
    pigment { color rgb <0.4, 0.5, 0.95> }
}
prism { conic_sweep linear_spline 0.3, 1, 5, <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>
    rotate <180, 0, 0> translate <0, 1.05, -1.5>
    pigment { color rgb <0.9, 0.8, 0.3> }
}
