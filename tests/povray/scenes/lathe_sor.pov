// lathe_sor: surfaces of revolution: a linear_spline lathe (a cup with a hollow, closed
// profile), a cubic_spline lathe (a vase, control points at both ends), a bezier_spline lathe
// (a ring of two pieces) and two sors (a closed goblet foot, an open bowl whose inside shows).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { color rgb 0.7 } }
lathe { linear_spline 8,
    <0, 0>, <0.8, 0>, <0.9, 1.2>, <0.8, 1.2>, <0.7, 0.15>, <0, 0.15>, <0, 0>, <0, 0>
    translate <-2.4, 0, 0.5>
    pigment { color rgb <0.9, 0.5, 0.2> }
    finish { phong 0.4 }
}
lathe { cubic_spline 7,
    <0, -0.3>, <0, 0>, <0.6, 0.2>, <0.3, 1.0>, <0.5, 1.6>, <0.0, 1.7>, <0, 2>
    translate <-0.6, 0, 0.8>
    pigment { color rgb <0.3, 0.8, 0.4> }
}
lathe { bezier_spline 8,
    <0.6, 0.3>, <1.0, 0.3>, <1.0, 0.9>, <0.6, 0.9>,
    <0.6, 0.9>, <0.45, 0.9>, <0.45, 0.3>, <0.6, 0.3>
    rotate <-20, 0, 0> translate <1.0, 0.2, 0.6>
    pigment { color rgb <0.4, 0.5, 0.95> }
}
sor { 6, <0, 0>, <0.6, 0>, <0.25, 0.3>, <0.15, 0.8>, <0.5, 1.2>, <0.6, 1.3>
    translate <2.6, 0, 0.8>
    pigment { color rgb <0.9, 0.8, 0.3> }
}
sor { 5, <0.3, -0.2>, <0.1, 0>, <0.5, 0.3>, <0.8, 0.6>, <1.0, 0.9>
    open
    rotate <-35, 0, 0> translate <0.6, 0.3, -1.6>
    pigment { color rgb <0.8, 0.3, 0.7> }
}
