// prim_torus_spindle: a spindle torus (major radius 0.001, minor 1), lit from the upper left.
// Its quartic has its roots in close pairs; snell polishes each on the distance it belongs to,
// so shadow rays leave the surface cleanly (it was speckled by shadow acne). POV-Ray needs
// `sturm` here to be clean too (without it, it is speckled).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0, 0> angle 40 }
light_source { <-3, 4, -3> color rgb 1 }
background { color rgb 0.2 }
torus {
    0.001, 1
    sturm
    pigment { color rgb <0.9, 0.6, 0.3> }
    finish { ambient 0.1 diffuse 0.8 }
    rotate x * 30
}
