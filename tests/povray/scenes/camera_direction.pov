// camera_direction: a camera given by location, direction, right and up only, no look_at and
// no angle: direction <0, 0, 1.5> is a longer focal length than the default 1 (a narrower
// view); right <1.33, 0, 0> and up <0, 1, 0> as POV-Ray's defaults. Checks the ray formula
// direction + u * right + v * up without any look_at processing.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.8, -5> direction <0, 0, 1.5> right <1.33, 0, 0> up <0, 1, 0> }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane {
    y, 0
    pigment { checker color rgb 0.85 color rgb 0.4 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 5
    pigment { color rgb <0.6, 0.6, 0.7> }
    finish { ambient 0.3 diffuse 0.6 }
}
sphere { <-0.8, 0.6, 0>, 0.6 pigment { color rgb <0.9, 0.3, 0.2> } }
box { <0.3, 0, -0.4>, <1.3, 1, 0.6> pigment { color rgb <0.3, 0.7, 0.9> } }
