// prim_box: a box alone, rotated so three faces show with three different shadings. Checks
// the slab test and the face normals, and edges between faces.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -3> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
box {
    <-0.8, -0.6, -0.7>, <0.8, 0.6, 0.7>
    rotate <10, 35, 0>
    pigment { color rgb <0.3, 0.7, 0.9> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 30 }
}
