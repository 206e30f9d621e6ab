// text_timrom: a string in timrom.ttf (Debian fonts-povray), turned so that the glyph sides
// show: quadratic outline pieces extruded along z, holes (g, &, o), kerning (AV, Wo) and the
// shadows glyphs cast on each other.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 0.4, -3> look_at <1.5, 0.4, 0> angle 60 }
light_source { <-4, 6, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
text { ttf "timrom.ttf" "AVg&Wo!" 0.3, <0.05, 0>
    rotate <0, -20, 0>
    pigment { color rgb <0.9, 0.6, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
}
