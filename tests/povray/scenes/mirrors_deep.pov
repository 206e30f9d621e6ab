// mirrors_deep: two parallel mirrors facing each other with max_trace_level 20 and
// adc_bailout 0, so the corridor of reflections goes 19 bounces deep before the ray tree
// is cut off (the last images are black, as POV-Ray returns black past the limit).
// Mirrors reflect 95% with a slight tint so each image is distinguishable.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 20 adc_bailout 0 }
camera { location <-1.2, 1.4, -1.2> look_at <2, 1.1, 1.2> angle 55 }
light_source { <0, 3, -1> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.8 color rgb 0.3 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
box {
    <-2.05, 0.2, -2>, <-2, 2.5, 3>
    pigment { color rgb <0.9, 1, 0.9> }
    finish { ambient 0 diffuse 0 reflection 0.95 }
}
box {
    <2, 0.2, -2>, <2.05, 2.5, 3>
    pigment { color rgb <0.9, 1, 0.9> }
    finish { ambient 0 diffuse 0 reflection 0.95 }
}
plane {
    z, 3
    pigment { color rgb <0.85, 0.75, 0.55> }
    finish { ambient 0.2 diffuse 0.7 }
}
sphere {
    <0.4, 0.8, 1>, 0.4
    pigment { color rgb <0.9, 0.2, 0.1> }
}
