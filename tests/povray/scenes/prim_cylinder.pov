// prim_cylinder: a closed cylinder alone, tilted so one end cap shows. Checks the curved
// side, the cap and the edge where they meet.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
cylinder {
    <-0.3, -1, 0.2>, <0.4, 1, -0.3>, 0.7
    pigment { color rgb <0.9, 0.8, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 50 }
}
