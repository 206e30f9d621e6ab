// fog: a constant fog (with a transmit floor) and a ground fog (offset, alt, a rotated up
// vector) layered over a row of spheres receding into the distance, a plane to the horizon and
// the background; a mirror shows fog along reflected rays too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 60 }
light_source { <-10, 20, -10> rgb 1 }
background { rgb <0.1, 0.2, 0.5> }
fog { distance 40 rgbt <0.8, 0.8, 0.9, 0.1> }
fog { fog_type 2 distance 3 rgbf <0.9, 0.7, 0.5, 0.3> fog_offset 0.3 fog_alt 0.6 up y rotate 5 * z }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.4 } }
#for (I, 0, 6)
sphere { <-2 + I, 0.5, I * 3>, 0.5 pigment { rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
#end
sphere { <2, 1, -1>, 0.8 pigment { rgb 0.1 } finish { reflection 0.8 } }
