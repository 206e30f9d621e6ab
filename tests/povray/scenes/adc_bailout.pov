// adc_bailout: the ray tree is also cut where a ray's contribution gets small. Two facing
// mirrors reflecting 70% each, max_trace_level 60, adc_bailout 0.1: the seventh reflected
// ray would carry 0.7^7 = 0.08 < 0.1 of the pixel and is not traced (it counts as black), so
// the corridor shows six reflections although the trace level would allow 59. POV-Ray's
// picture is identical to this scene with max_trace_level 7 and adc_bailout 0.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 60 adc_bailout 0.1 }
camera { location <-1.2, 1.4, -1.2> look_at <2, 1.1, 1.2> angle 55 }
light_source { <0, 3, -1> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.8 color rgb 0.3 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 3
    pigment { color rgb <0.85, 0.75, 0.55> }
    finish { ambient 0.2 diffuse 0.7 }
}
box {
    <-2.05, 0.2, -2>, <-2, 2.5, 3>
    pigment { color rgb 1 }
    finish { ambient 0 diffuse 0 reflection 0.7 }
}
box {
    <2, 0.2, -2>, <2.05, 2.5, 3>
    pigment { color rgb 1 }
    finish { ambient 0 diffuse 0 reflection 0.7 }
}
sphere {
    <0.4, 0.8, 1>, 0.4
    pigment { color rgb <0.9, 0.2, 0.1> }
}
