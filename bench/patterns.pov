// The pattern-heavy benchmark of issue 9: granite, marble and wood textures with a bump normal
// under a 5x5 area light, at 640x480 +A0.3 (bench/compare_povray.py bench/patterns.pov).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 8, -5> color rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1 }
light_source { <5, 4, -3> color rgb 0.3 }
plane { y, 0
    pigment { wood turbulence 0.08 color_map { [0 rgb <0.6, 0.35, 0.15>] [0.7 rgb <0.45, 0.25, 0.1>] [1 rgb <0.3, 0.15, 0.05>] } scale 0.3 rotate <0, 20, 90> }
    normal { bumps 0.2 scale 0.1 }
    finish { ambient 0.1 diffuse 0.8 phong 0.3 } }
sphere { <-1.6, 1, 0>, 1
    pigment { granite color_map { [0 rgb <0.9, 0.85, 0.8>] [0.5 rgb <0.5, 0.45, 0.4>] [1 rgb <0.1, 0.1, 0.1>] } scale 0.8 }
    normal { bumps 0.3 scale 0.2 }
    finish { phong 0.6 phong_size 60 } }
sphere { <0.6, 1, 0.5>, 1
    pigment { marble turbulence 0.9 color_map { [0 rgb <0.95, 0.95, 0.9>] [0.8 rgb <0.6, 0.6, 0.65>] [1 rgb <0.2, 0.2, 0.3>] } scale 0.7 }
    finish { phong 0.8 reflection 0.1 } }
box { <1.8, 0, -1.6>, <2.8, 1, -0.6>
    pigment { agate scale 0.5 }
    normal { wrinkles 0.4 scale 0.3 }
    finish { specular 0.5 roughness 0.02 } }
