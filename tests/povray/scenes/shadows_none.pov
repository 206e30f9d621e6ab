// shadows_none: no_shadow and shadowless. Two lights: a normal one on the left and a
// `shadowless` one on the right (it lights surfaces but never casts shadows). The left
// sphere is ordinary (one shadow, from the left light only); the right sphere is
// `no_shadow` (it casts no shadow from any light, yet is lit normally).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5.5> look_at <0, 0.4, 0> angle 50 }
light_source { <-4, 5, -2> color rgb 0.8 }
light_source { <4, 5, -2> color rgb 0.6 shadowless }
background { color rgb <0.2, 0.22, 0.25> }
plane {
    y, 0
    pigment { color rgb 0.85 }
    finish { ambient 0.1 diffuse 0.8 }
}
sphere {
    <-1, 0.6, 0.3>, 0.6
    pigment { color rgb <0.9, 0.4, 0.2> }
}
sphere {
    <1.2, 0.6, 0.3>, 0.6
    pigment { color rgb <0.3, 0.6, 0.9> }
    no_shadow
}
