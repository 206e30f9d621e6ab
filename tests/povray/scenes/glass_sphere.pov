// glass_sphere: a clear glass sphere (ior 1.5) in front of a checkered wall and above a
// checkered floor. Checks refraction on entry and exit (the wall is seen inverted through
// the sphere), the interior stack for one medium, and constant reflection.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1, -5> look_at <0, 0.4, 0> angle 45 }
light_source { <-3, 5, -5> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane {
    z, 2.5
    pigment { checker color rgb <0.9, 0.9, 0.85> color rgb <0.8, 0.2, 0.2> scale 0.5 }
    finish { ambient 0.3 diffuse 0.6 }
}
plane {
    y, -1
    pigment { checker color rgb 0.8 color rgb 0.3 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
sphere {
    <0, 0.2, 0>, 1
    pigment { color rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection 0.08 phong 0.9 phong_size 120 }
    interior { ior 1.5 }
}
