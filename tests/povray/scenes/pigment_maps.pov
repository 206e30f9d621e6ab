// pigment_maps: pigment_map and block patterns of pigments: a checker of a solid pigment and
// a gradient whose pigment_map blends a colour into a checker (the floor), a gradient
// pigment_map of a colour, a scaled checker and a declared bozo (left sphere: blends between
// entries, entries with their own transforms), a hexagon of three pigments one of them a
// turbulent marble (right sphere), a brick of a grey and a wood pigment (the box).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.3, 0> angle 50 }
light_source { <-3, 5, -5> rgb 1 }
#declare Bz = pigment { bozo scale 0.3 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, -1
  pigment { checker pigment { rgb <0.8, 0.8, 0.7> }
            pigment { gradient x pigment_map { [0 rgb <1, 0, 0>] [1 checker rgb 0 rgb 1 scale 0.25] } }
            scale 2 } }
sphere { <-1.2, 0, 0>, 0.9
  pigment { gradient y
            pigment_map { [0.2 rgb <0, 0, 1>] [0.5 checker rgb <1, 1, 0> rgb <0, 1, 1> scale 0.2] [0.8 Bz] }
            scale 0.8 translate y * -0.4 }
  finish { phong 0.5 } }
sphere { <1.2, 0, 0>, 0.9
  pigment { hexagon pigment { rgb <1, 0.5, 0> } pigment { marble turbulence 0.5 } pigment { rgb <0.2, 0.8, 0.2> }
            scale 0.25 rotate x * 90 } }
box { <-0.4, -1, -1.8>, <0.4, -0.2, -1>
  pigment { brick pigment { rgb 0.3 } pigment { wood scale 0.1 } brick_size <0.3, 0.15, 0.3> mortar 0.03 } }
