// reflection_falloff: variable reflection without Fresnel. reflection { 0.05, 0.9 falloff F }
// blends from the minimum (seen face-on) to the maximum (grazing) by (1 - cos)^F: left
// falloff 1, middle falloff 3, right a constant reflection 0.5 for comparison, all over a
// checkered floor and in front of a striped wall.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5.5> look_at <0, 0.6, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.9 color rgb 0.3 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 4
    pigment { checker color rgb <0.9, 0.4, 0.2> color rgb <1, 0.9, 0.7> scale <0.6, 20, 1> }
    finish { ambient 0.4 diffuse 0.5 }
}
plane {
    z, -8
    pigment { checker color rgb <0.2, 0.4, 0.9> color rgb <0.9, 0.9, 1> scale <0.6, 20, 1> }
    finish { ambient 0.4 diffuse 0.5 }
}
#declare Ball = sphere { 0, 0.65 pigment { color rgb 0.1 } }
object { Ball translate <-1.6, 0.65, 0>
         finish { ambient 0 diffuse 0.3 reflection { 0.05, 0.9 falloff 1 } } }
object { Ball translate <0, 0.65, 0>
         finish { ambient 0 diffuse 0.3 reflection { 0.05, 0.9 falloff 3 } } }
object { Ball translate <1.6, 0.65, 0>
         finish { ambient 0 diffuse 0.3 reflection 0.5 } }
