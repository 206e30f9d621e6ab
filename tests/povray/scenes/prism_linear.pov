// prism_linear: linear_spline prisms with linear_sweep: a ten-sided shape with a square hole (two
// sub-profiles, even-odd inside), an open one whose inside shows, and a tilted one
// cut by a sphere (CSG spans through the caps and walls).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.3, 0> angle 55 }
light_source { <-5, 8, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { color rgb 0.7 } }
prism { linear_sweep linear_spline 0, 1, 15,
    <1, 0>, <0.31, 0.24>, <0.31, 0.95>, <-0.12, 0.38>, <-0.81, 0.59>, <-0.38, 0>,
    <-0.81, -0.59>, <-0.12, -0.38>, <0.31, -0.95>, <1, 0>,
    <-0.1, -0.1>, <0.1, -0.1>, <0.1, 0.1>, <-0.1, 0.1>, <-0.1, -0.1>
    translate <-1.8, 0, 0.5>
    pigment { color rgb <0.9, 0.5, 0.2> }
    finish { phong 0.4 }
}
prism { 0.2, 1.2, 5, <-0.6, -0.6>, <0.6, -0.6>, <0.6, 0.6>, <-0.6, 0.6>, <-0.6, -0.6>
    open
    rotate <-30, 20, 0> translate <0.3, 0.2, 0>
    pigment { color rgb <0.3, 0.8, 0.4> }
}
difference {
    prism { -0.5, 0.5, 4, <0, 0.8>, <0.8, -0.6>, <-0.8, -0.6>, <0, 0.8> rotate <0, 0, 20> }
    sphere { <0.3, 0.5, -0.2>, 0.5 }
    translate <2, 0.6, 0>
    pigment { color rgb <0.4, 0.5, 0.95> }
}
