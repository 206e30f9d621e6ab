// max_trace_level_1: max_trace_level 1 traces camera rays only. The mirror sphere and the
// glass sphere show black where reflected and refracted light would be (POV-Ray returns
// black past the limit, not the background); their own diffuse and highlight terms and the
// shadows remain.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 1 }
camera { location <0, 1.5, -5> look_at <0, 0.5, 0> angle 45 }
light_source { <-3, 5, -5> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.85 color rgb 0.35 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 4
    pigment { color rgb <0.7, 0.6, 0.5> }
    finish { ambient 0.3 diffuse 0.6 }
}
sphere {
    <-0.9, 0.8, 0.5>, 0.8
    pigment { color rgb 0.8 }
    finish { ambient 0 diffuse 0.1 reflection 0.8 phong 0.8 phong_size 100 }
}
sphere {
    <0.9, 0.7, -0.2>, 0.7
    pigment { color rgbf <1, 1, 1, 0.9> }
    finish { ambient 0 diffuse 0.1 phong 0.8 phong_size 100 }
    interior { ior 1.5 }
}
