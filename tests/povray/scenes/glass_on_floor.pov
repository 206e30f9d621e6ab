// glass_on_floor: transparent objects resting exactly on the floor: a filtering box whose
// bottom face lies in the floor plane y = 0, and a glass sphere (ior 1.5) touching the floor
// at one point. A ray that passes through the box reaches its bottom face and the floor at
// the same distance; the floor seen through the box must be smoothly filtered, without
// speckles or gaps along the base (the ray must not slip between the two coincident
// surfaces), and the sphere's contact point must show no hole.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 2.5, -5.5> look_at <0, 0.5, 0.5> angle 35 }
light_source { <0.5, 6, 5> color rgb 1 }
light_source { <-4, 5, -4> color rgb 0.5 }
background { color rgb <0.2, 0.22, 0.25> }
plane {
    y, 0
    pigment { checker color rgb 0.9 color rgb 0.5 scale 0.25 }
    finish { ambient 0.1 diffuse 0.8 }
}
box {
    <-0.5, 0, -0.25>, <0.5, 1.2, 0.25>
    translate <-0.7, 0, 1>
    pigment { color rgbf <1, 0.15, 0.1, 0.8> }
}
sphere {
    <0.8, 0.5, 0.6>, 0.5
    pigment { color rgbf <1, 1, 1, 0.95> }
    finish { ambient 0 diffuse 0 reflection 0.05 }
    interior { ior 1.5 }
}
