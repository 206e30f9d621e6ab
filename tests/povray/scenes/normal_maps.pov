// normal_maps: normal_map and block patterns of normals: a checker of bumps and ripples on the
// floor, a gradient normal_map blending bumps into wrinkles (left sphere: the perturbed normals
// blended), a hexagon of dents, granite and waves under reflection and specular (right).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.2, 0> angle 50 }
light_source { <-3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, -1 pigment { rgb 0.8 } normal { checker normal { bumps 0.8 scale 0.1 } normal { ripples 0.6 scale 0.5 } scale 0.8 } finish { phong 0.6 } }
sphere { <-1.2, 0, 0>, 0.9 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.9 phong_size 60 }
  normal { gradient y normal_map { [0.3 bumps 0.9 scale 0.05] [0.7 wrinkles 0.7 scale 0.2] } scale 0.6 } }
sphere { <1.2, 0, 0>, 0.9 pigment { rgb <0.3, 0.5, 0.9> } finish { reflection 0.3 specular 0.6 }
  normal { hexagon normal { dents 0.9 scale 0.2 } normal { granite 0.4 scale 0.5 } normal { waves 0.5 scale 0.3 } scale 0.3 rotate x * 90 } }
