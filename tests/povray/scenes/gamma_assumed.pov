// gamma_assumed: assumed_gamma 2.2 (POV-Ray 3.7 then writes each rendered value v as the
// linear light v^2.2, so flat colours come out as written and lighting is "gamma space").
// Lit spheres and flat tiles of several greys and colours.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 1, -6> look_at <0, 0.3, 0> angle 45 }
light_source { <-3, 5, -4> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.25 } finish { ambient 0.2 diffuse 0.8 } }
sphere { <-1.2, 0, 0>, 0.8 pigment { color rgb <0.8, 0.3, 0.1> } finish { phong 0.6 } }
sphere { <1.2, 0, 0>, 0.8 pigment { color rgb <0.2, 0.5, 0.9> } finish { ambient 0.3 diffuse 0.5 } }
box { <-0.4, -1, -1.5>, <0.4, 1.5, -1.4> pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 2.5 translate -y } finish { ambient 1 diffuse 0 } }
