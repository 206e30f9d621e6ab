// text_fonts: the other three fonts of Debian's fonts-povray, one line each: cyrvetic.ttf
// (kerned sans serif), crystal.ttf (thin strokes) and povlogo.ttf (a symbol font, Macintosh
// Roman map), thin and thick, one seen from below, one in a difference.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2.3, 1.3, -5.5> look_at <2.3, 1.1, 0> angle 60 }
light_source { <-3, 8, -6> color rgb 1 }
background { color rgb <0.25, 0.25, 0.3> }
text { ttf "cyrvetic.ttf" "Type AWAY" 0.2, 0
    translate <0, 2, 0>
    pigment { color rgb <0.9, 0.3, 0.2> }
}
text { ttf "crystal.ttf" "Crystal" 0.5, <0.02, 0.01>
    rotate <-25, 10, 0> translate <0, 1, 0>
    pigment { color rgb <0.3, 0.8, 0.4> }
    finish { phong 0.6 }
}
difference {
    box { <-0.2, -0.2, 0>, <3.6, 0.9, 0.3> }
    text { ttf "povlogo.ttf" "PPP" 1, <0.3, 0> translate <0, 0, -0.1> }
    rotate <0, 15, 0>
    pigment { color rgb <0.4, 0.5, 0.9> }
}
