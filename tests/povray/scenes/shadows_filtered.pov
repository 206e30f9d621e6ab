// shadows_filtered: shadows of transparent occluders. Left pane: red with filter 0.8, a red
// shadow. Middle pane: red with transmit 0.8, a grey shadow. Right: two overlapping filter
// panes (green behind blue), whose overlapping shadow is the product of both filters.
// Front: a glass sphere with ior 1.5 and filter 0.9: shadow rays are not refracted, so its
// shadow is a plain filtered disc without a caustic.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -5.5> look_at <0, 0.2, 0.5> angle 50 }
light_source { <0.5, 6, 5> color rgb 1 }
background { color rgb <0.2, 0.22, 0.25> }
plane {
    y, 0
    pigment { color rgb 0.9 }
    finish { ambient 0.1 diffuse 0.8 }
}
#declare Pane = box { <-0.5, 0, -0.03>, <0.5, 1.2, 0.03> }
object { Pane translate <-1.8, 0, 1> pigment { color rgbf <1, 0.15, 0.1, 0.8> } }
object { Pane translate <-0.4, 0, 1> pigment { color rgbt <1, 0.15, 0.1, 0.8> } }
object { Pane translate <1.1, 0, 1.6> pigment { color rgbf <0.1, 1, 0.2, 0.8> } }
object { Pane translate <1.4, 0, 0.9> pigment { color rgbf <0.2, 0.3, 1, 0.8> } }
sphere {
    <-0.6, 0.45, -1.2>, 0.45
    pigment { color rgbf <1, 1, 0.9, 0.9> }
    finish { ambient 0 diffuse 0 }
    interior { ior 1.5 }
}
