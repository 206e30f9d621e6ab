// tir_prism: total internal reflection. A right-angle glass prism (ior 1.5): rays entering
// its front face meet the diagonal face from inside at about 45 degrees, beyond the critical
// angle asin(1/1.5) = 41.8 degrees, and are reflected completely; the front face shows the
// red ball standing to the right of the prism. Checks that the refracted weight turns into
// reflection (POV-Ray's method) and that no light leaks out of the diagonal face there.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 0.8, -4> look_at <0, 0.5, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.25, 0.3, 0.45> }
plane {
    y, 0
    pigment { checker color rgb 0.85 color rgb 0.35 scale 0.4 }
    finish { ambient 0.2 diffuse 0.7 }
}
intersection {
    box { <-0.6, 0, -0.6>, <0.6, 1.2, 0.6> }
    plane { <-1, 0, 1>, 0 }
    pigment { color rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 }
    interior { ior 1.5 }
    translate <-0.3, 0.001, 0>
}
plane {
    z, 3
    pigment { color rgb <0.5, 0.55, 0.7> }
    finish { ambient 0.3 diffuse 0.6 }
}
sphere {
    <1.3, 0.4, 0>, 0.4
    pigment { color rgb <0.9, 0.15, 0.1> }
    finish { ambient 0.1 diffuse 0.7 }
}
