// gamma_legacy: #version 3.6 without assumed_gamma: POV-Ray 3.7 applies no gamma handling and
// writes each rendered value v as v * 255 (a scene with no #version at all does the same).
#version 3.6;
camera { location <0, 1, -6> look_at <0, 0.3, 0> angle 45 }
light_source { <-3, 5, -4> color rgb 1 }
background { color rgb <0.3, 0.4, 0.6> }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.25 } finish { ambient 0.2 diffuse 0.8 } }
sphere { <-1.2, 0, 0>, 0.8 pigment { color rgb <0.8, 0.3, 0.1> } finish { phong 0.6 } }
sphere { <1.2, 0, 0>, 0.8 pigment { color rgb <0.2, 0.5, 0.9> } finish { ambient 0.3 diffuse 0.5 } }
box { <-0.4, -1, -1.5>, <0.4, 1.5, -1.4> pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 2.5 translate -y } finish { ambient 1 diffuse 0 } }
