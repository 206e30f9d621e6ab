// highlights: the local illumination terms, one sphere each. Top row: phong 1 with
// phong_size 10, 60 and 300 (wider to tighter). Bottom row: specular 1 with roughness 0.1,
// 0.02 and 0.002, and brilliance 0.5, 1 and 5 (how fast the diffuse term falls off towards
// the terminator) on the same spheres.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -6> look_at <0, 0.6, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.15, 0.15, 0.2> }
#declare P = pigment { color rgb <0.8, 0.3, 0.2> }
sphere { <-1.4, 1.25, 0>, 0.55 pigment { P } finish { phong 1 phong_size 10 } }
sphere { <0, 1.25, 0>, 0.55    pigment { P } finish { phong 1 phong_size 60 } }
sphere { <1.4, 1.25, 0>, 0.55  pigment { P } finish { phong 1 phong_size 300 } }
sphere { <-1.4, 0, 0>, 0.55
         pigment { P } finish { specular 1 roughness 0.1 brilliance 0.5 } }
sphere { <0, 0, 0>, 0.55
         pigment { P } finish { specular 1 roughness 0.02 brilliance 1 } }
sphere { <1.4, 0, 0>, 0.55
         pigment { P } finish { specular 1 roughness 0.002 brilliance 5 } }
