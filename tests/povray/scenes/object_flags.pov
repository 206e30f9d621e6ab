// object_flags: no_image (a red sphere the camera does not see, yet it casts a shadow and
// shows in the mirror), no_reflection (a green box seen directly but missing from the
// mirror) and double_illuminate (a thin yellow disc lit from behind shows the light on the
// side facing the camera; its twin without the flag stays dark).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> angle 55 }
light_source { <3, 6, 4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { color rgb 0.7 } }
box { <-3, 0, 2>, <3, 3, 2.2> pigment { color rgb 0.1 } finish { reflection 0.8 } }
sphere { <-1.5, 0.7, 0>, 0.7 no_image pigment { color rgb <0.9, 0.2, 0.1> } }
box { <0.2, 0, -0.5>, <1.2, 1, 0.5> rotate <0, 25, 0> no_reflection
    pigment { color rgb <0.2, 0.8, 0.3> } }
disc { <-0.4, 1.8, -1>, <0, 0, -1>, 0.35 double_illuminate pigment { color rgb <0.9, 0.8, 0.2> } }
disc { <0.6, 1.8, -1>, <0, 0, -1>, 0.35 pigment { color rgb <0.9, 0.8, 0.2> } }
