// texture_maps: patterned textures. A checker of two textures (one reflective) on the floor,
// a gradient texture_map between a phong red and a reflective bumpy blue (left sphere: both
// textures shaded in full and blended, normals included), the old tiles { } form on the box,
// and a texture_map whose entry is a declared layered texture (right sphere).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.3, 0> angle 50 }
light_source { <-3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
#declare T1 = texture { pigment { rgb <0.9, 0.2, 0.1> } finish { phong 1 } }
#declare T2 = texture { pigment { rgb <0.2, 0.3, 0.9> } finish { reflection 0.4 } normal { bumps 0.5 scale 0.1 } }
#declare L = texture { pigment { rgb <0.1, 0.6, 0.1> } finish { phong 0.8 } }
             texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [1 rgbf <1, 0.8, 0, 0.6>] } scale 0.3 } }
plane { y, -1 texture { checker texture { pigment { rgb <0.8, 0.8, 0.7> } }
                                texture { pigment { rgb 0.2 } finish { reflection 0.3 } } scale 0.7 } }
sphere { <-1.2, 0, 0>, 0.9 texture { gradient y texture_map { [0.3 T1] [0.7 T2] } scale 0.6 translate -0.3 * y } }
sphere { <1.2, 0, 0>, 0.9 texture { spherical texture_map { [0.2 L] [0.6 pigment { rgb <0.9, 0.9, 0.2> } finish { specular 0.6 }] } scale 1.2 } }
box { <-0.4, -1, -1.75>, <0.4, -0.2, -1>
  texture { tiles { texture { T1 } tile2 texture { pigment { rgb <1, 1, 0> } } } scale 0.2 } }
