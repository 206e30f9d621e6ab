// camera_sky: look_at with a tilted sky vector (sky <0.4, 1, 0>): the camera rolls so that
// the sky direction points up in the picture, and the horizon of the floor is tilted.
// Checks the camera's basis built from direction, sky and look_at.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> sky <0.4, 1, 0> look_at <0, 0.3, 0> angle 50 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.85 color rgb 0.4 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 5
    pigment { color rgb <0.8, 0.7, 0.5> }
    finish { ambient 0.3 diffuse 0.6 }
}
box {
    <-0.4, 0, -0.4>, <0.4, 1.2, 0.4>
    pigment { color rgb <0.9, 0.4, 0.2> }
}
