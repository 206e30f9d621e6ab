// camera_right_up: explicit right and up vectors with an aspect ratio other than the
// image's: right <2, 0, 0> and up <0, 1, 0> on a 4:3 image squeeze the picture
// horizontally, so the sphere shows as an ellipse narrower than it is tall. No look_at: the
// camera looks along its default direction <0, 0, 1>.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4> right <2, 0, 0> up <0, 1, 0> }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane {
    y, -1
    pigment { checker color rgb 0.85 color rgb 0.4 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 4
    pigment { color rgb <0.5, 0.5, 0.6> }
    finish { ambient 0.3 diffuse 0.6 }
}
sphere { <0, 0.2, 0>, 1 pigment { color rgb <0.9, 0.5, 0.2> } }
