// combo_lens: CSG, refraction and a pigment transform together: a biconvex lens (the
// intersection of two spheres, ior 1.5) held over a checkered floor whose checks are
// scaled to 0.15; the lens magnifies the checks beneath it. A box carries a rotated checker.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 4, -2.5> look_at <0, 0, 0.3> angle 50 }
light_source { <-3, 7, -3> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane {
    y, 0
    pigment { checker color rgb 0.95 color rgb 0.15 scale 0.15 }
    finish { ambient 0.2 diffuse 0.7 }
}
intersection {
    sphere { <0, -1.8, 0>, 2 }
    sphere { <0, 1.8, 0>, 2 }
    pigment { color rgbf <1, 1, 1, 1> }
    finish { ambient 0 diffuse 0 reflection { 0, 1 fresnel on } conserve_energy }
    interior { ior 1.5 }
    rotate -30 * x
    translate <0, 1, 0.2>
}
box {
    <-0.4, 0, -0.4>, <0.4, 0.5, 0.4>
    pigment { checker color rgb <0.9, 0.3, 0.2> color rgb <1, 1, 0.9> scale 0.2 rotate 45 * y }
    translate <1.3, 0, -0.3>
}
