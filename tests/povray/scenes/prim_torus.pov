// prim_torus: a torus (major radius 1, minor 0.35) tilted so the hole shows and the rays
// graze the inner rim. Checks the quartic solver (up to four roots along a ray) and the
// torus normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
torus {
    1, 0.35
    rotate <-55, 0, 15>
    pigment { color rgb <0.3, 0.6, 0.95> }
    finish { ambient 0.1 diffuse 0.7 phong 0.7 phong_size 60 }
}
