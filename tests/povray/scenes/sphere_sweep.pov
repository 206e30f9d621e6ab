// sphere_sweep: a linear_spline sweep (spheres joined by tangent cones, radii growing and
// shrinking, a sharp bend), a b_spline sweep (approximating its control spheres) and a
// cubic_spline sweep (through its inner spheres), lit to show the envelope's highlights.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 0.5, 0> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, -1 pigment { color rgb 0.6 } }
sphere_sweep { linear_spline 4, <-2, 0, 0>, 0.3, <-1, 1, 0>, 0.5, <0, 0, 0.5>, 0.2, <0.5, 1, 0>, 0.4
    pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.5 } }
sphere_sweep { b_spline 6, <0.5, -0.5, 0>, 0.2, <1, 0, 0>, 0.2, <1.5, 1.5, 0>, 0.4,
    <2.5, 1, 0>, 0.2, <2.5, 0, 0>, 0.3, <2, -0.5, 0>, 0.2
    pigment { color rgb <0.4, 0.8, 0.5> } finish { phong 0.5 } }
sphere_sweep { cubic_spline 6, <-2.5, -1, -1>, 0.1, <-2.5, -0.5, -1>, 0.15, <-1.5, -0.2, -1.5>, 0.3,
    <-0.5, -0.6, -1.5>, 0.15, <0.5, -0.3, -2>, 0.25, <1, 0, -2>, 0.1
    pigment { color rgb <0.5, 0.6, 0.95> } finish { phong 0.5 } }
