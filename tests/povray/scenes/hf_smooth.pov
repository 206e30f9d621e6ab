// hf_smooth: a function height field with smooth normals next to the same field flat, and an
// image height field with smooth normals. snell interpolates vertex normals from the central
// differences of the heights; POV-Ray's own vertex normals differ (see README.md), so the
// shading of the smooth fields differs slightly while their outlines and shadows match.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.6, -4.6> look_at <0, 0.2, 0.2> angle 50 }
light_source { <-4, 9, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.45> }
plane { y, -0.01 pigment { color rgb 0.6 } }
#declare F = function { 0.5 + 0.4 * sin(8 * x) * sin(6 * y) }
height_field { function 40, 30 { F(x, y, z) } smooth
    translate <-0.5, 0, -0.5> scale <1.6, 0.6, 1.6> translate <-1, 0, 0>
    pigment { color rgb <0.7, 0.7, 0.9> } finish { phong 0.5 } }
height_field { function 40, 30 { F(x, y, z) }
    translate <-0.5, 0, -0.5> scale <1.6, 0.6, 1.6> translate <1, 0, 0>
    pigment { color rgb <0.7, 0.7, 0.9> } finish { phong 0.5 } }
height_field { pgm "hf_terrain.pgm" smooth
    translate <-0.5, 0, -0.5> scale <2, 0.5, 1.2> translate <0, 0, 1.6>
    pigment { color rgb <0.8, 0.6, 0.3> } }
