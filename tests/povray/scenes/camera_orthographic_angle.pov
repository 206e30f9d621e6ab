// camera_orthographic_angle: orthographic with an angle (the view's width is that of the
// perspective camera at the look_at distance: 2 d tan(angle / 2)) next to explicit right and up
// sizes, which an angle overrides; a reflective sphere (reflected rays start from the parallel
// ray's hit).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 3, -8> right 2 * x up 1.5 * y look_at <0, 0.5, 0> angle 40 }
light_source { <-5, 10, -8> rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.3 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb 0.2 } finish { reflection 0.6 phong 0.8 } }
sphere { <1.6, 0.4, 1>, 0.4 pigment { rgb <0.2, 0.8, 0.3> } }
