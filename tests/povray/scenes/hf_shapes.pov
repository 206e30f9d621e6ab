// hf_shapes: height fields: a PGM image (flat triangles, POV-Ray's diagonal split, the image's
// top row at z = 1), the same image with water_level (the low parts left out), a function
// height field (f(x, 1 - z, 0) on a 40 x 30 grid), and a height field cut by a sphere in an
// intersection (the solid under the surface, its sides no surfaces).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.2, -5.2> look_at <0, 0.3, 0.4> angle 55 }
light_source { <-4, 9, -6> color rgb 1 }
light_source { <5, 6, -2> color rgb 0.4 shadowless }
background { color rgb <0.2, 0.3, 0.45> }
plane { y, -0.01 pigment { color rgb 0.6 } }
height_field { pgm "hf_terrain.pgm"
    translate <-0.5, 0, -0.5> scale <2.2, 0.8, 2.2> translate <-1.3, 0, 1.1>
    pigment { color rgb <0.8, 0.6, 0.3> } }
height_field { pgm "hf_terrain.pgm" water_level 0.45
    translate <-0.5, 0, -0.5> scale <2.2, 0.8, 2.2> rotate y * 30 translate <1.3, 0, 1.2>
    pigment { color rgb <0.4, 0.7, 0.4> } }
height_field { function 40, 30 { 0.5 + 0.4 * sin(8 * x) * sin(6 * y) }
    translate <-0.5, 0, -0.5> scale <1.6, 0.6, 1.6> translate <-1.2, 0, -1.2>
    pigment { color rgb <0.7, 0.7, 0.9> } finish { phong 0.5 } }
intersection {
    height_field { function 30, 30 { 0.3 + 0.5 * x * y } translate <-0.5, 0, -0.5> scale 1.8 }
    sphere { <0, 0.2, 0>, 0.8 }
    translate <1.2, 0, -1.1>
    pigment { color rgb <0.9, 0.4, 0.4> }
}
