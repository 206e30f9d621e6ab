// camera_angle: a narrow field of view (angle 20) from far away, looking at a row of
// spheres at different distances. Checks that `angle` sets the horizontal field of view
// (with the default right vector, 1.33 long) and the perspective foreshortening.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <3, 3, -12> look_at <0, 0.3, 0> angle 20 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane {
    y, -0.5
    pigment { checker color rgb 0.85 color rgb 0.4 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 4
    pigment { color rgb <0.6, 0.55, 0.5> }
    finish { ambient 0.3 diffuse 0.6 }
}
sphere { <-1.2, 0, -1>, 0.5 pigment { color rgb <0.9, 0.3, 0.2> } }
sphere { <0, 0, 0>, 0.5 pigment { color rgb <0.3, 0.8, 0.3> } }
sphere { <1.2, 0, 1>, 0.5 pigment { color rgb <0.3, 0.4, 0.9> } }
