// ambient_light: global_settings { ambient_light <0.6, 0.3, 1> } scales every object's
// ambient term per channel. Three spheres with ambient 0, 0.3 and 1 (and diffuse 0.5): their
// unlit sides show ambient x ambient_light x pigment, tinted purple.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light <0.6, 0.3, 1> }
camera { location <0, 1, -5> look_at <0, 0.3, 0> angle 45 }
light_source { <5, 3, -2> color rgb 1 }
background { color rgb <0.1, 0.1, 0.1> }
#declare P = pigment { color rgb <0.9, 0.8, 0.6> }
sphere { <-1.4, 0.3, 0>, 0.6 pigment { P } finish { ambient 0 diffuse 0.5 } }
sphere { <0, 0.3, 0>, 0.6    pigment { P } finish { ambient 0.3 diffuse 0.5 } }
sphere { <1.4, 0.3, 0>, 0.6  pigment { P } finish { ambient 1 diffuse 0.5 } }
