// average_maps: the average pattern: a pigment_map of a checker, a gradient and a colour with
// weights 1, 2, 1 (floor), a normal_map of two waves and bumps, one entry without a weight
// (left sphere: normals averaged), a texture_map of a phong red and a reflective blue, 1:3.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.2, 0> angle 50 }
light_source { <-3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, -1 pigment { average pigment_map { [1 checker rgb 1 rgb 0] [2 gradient x color_map { [0 rgb <1,0,0>] [1 rgb <0,0,1>] }] [1 rgb <0,1,0>] } scale 0.5 } }
sphere { <-1.2, 0, 0>, 0.9 pigment { rgb <0.9, 0.8, 0.7> } finish { phong 1 phong_size 80 }
  normal { average normal_map { [gradient x, -5.0 scallop_wave scale 0.5] [2 gradient y, 5.0 triangle_wave scale 0.5] [bumps 0.6 scale 0.1] } } }
sphere { <1.2, 0, 0>, 0.9 texture { average texture_map { [1 pigment { rgb <1, 0, 0> } finish { phong 1 }] [3 pigment { rgb <0.2, 0.2, 1> } finish { reflection 0.5 }] } } }
