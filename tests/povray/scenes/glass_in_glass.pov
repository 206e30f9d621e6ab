// glass_in_glass: nested media. A glass sphere (ior 1.5) holds a sphere of water (ior 1.33)
// and an air bubble (ior 1.0), in front of a checkered wall. At the water's surface the
// relative ior is 1.33/1.5 (leaving glass for water), at the bubble's 1/1.5: the interior
// stack must supply the ior of the medium the ray is in. Refraction bends differently at
// each, and the bubble acts as a diverging lens.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }
camera { location <0, 0.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 5, -5> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane {
    z, 2.5
    pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.2, 0.3, 0.7> scale 0.4 }
    finish { ambient 0.3 diffuse 0.6 }
}
sphere {
    0, 1.5
    pigment { color rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection 0.05 }
    interior { ior 1.5 }
}
sphere {
    <-0.55, 0.1, -0.2>, 0.6
    pigment { color rgbf <0.8, 0.95, 1, 1> }
    finish { ambient 0 diffuse 0 }
    interior { ior 1.33 }
}
sphere {
    <0.6, -0.2, -0.3>, 0.5
    pigment { color rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 }
    interior { ior 1.0 }
}
