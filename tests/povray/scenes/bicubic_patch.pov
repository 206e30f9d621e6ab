// bicubic_patch: Bezier patches as POV-Ray renders them: 2^u_steps x 2^v_steps cells of two
// smooth triangles with the surface normals at their corners; a saddle (type 1, 3 x 3
// steps), a dome with a collapsed edge (type 0, 4 x 4 steps, flatness 0) and a coarse patch
// (u_steps 1, v_steps 2) whose facets show in the highlight.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0.4, 0> angle 50 }
light_source { <-4, 8, -5> color rgb 1 }
light_source { <4, 5, -3> color rgb 0.35 shadowless }
background { color rgb <0.25, 0.3, 0.4> }
plane { y, -0.5 pigment { color rgb 0.6 } }
bicubic_patch { type 1 u_steps 3 v_steps 3
    <0, 0, 2>, <1, 0, 0>, <2, 0, 0>, <3, 0, -2>,
    <0, 1, 0>, <1, 1, 0>, <2, 1, 0>, <3, 1, 0>,
    <0, 2, 0>, <1, 2, 0>, <2, 2, 0>, <3, 2, 0>,
    <0, 3, 2>, <1, 3, 0>, <2, 3, 0>, <3, 3, -2>
    rotate x * 90 scale 0.5 translate <-2.6, 0, -0.2>
    pigment { color rgb <0.9, 0.6, 0.3> } finish { phong 0.6 } }
bicubic_patch { type 0 flatness 0 u_steps 4 v_steps 4
    <-1, 0, -1>, <-0.33, 0, -1>, <0.33, 0, -1>, <1, 0, -1>,
    <-1, 0, -0.33>, <-0.33, 1.8, -0.33>, <0.33, 1.8, -0.33>, <1, 0, -0.33>,
    <-1, 0, 0.33>, <-0.33, 1.8, 0.33>, <0.33, 1.8, 0.33>, <1, 0, 0.33>,
    <0, 0, 1>, <0, 0, 1>, <0, 0, 1>, <0, 0, 1>
    translate <0.3, -0.5, 0.6>
    pigment { color rgb <0.4, 0.7, 0.9> } finish { phong 0.5 phong_size 60 } }
bicubic_patch { type 1 u_steps 1 v_steps 2
    <0, 0, 0>, <0.6, 0.8, 0>, <1.2, 0.8, 0>, <1.8, 0, 0>,
    <0, 0.6, 0.6>, <0.6, 1.4, 0.6>, <1.2, 1.4, 0.6>, <1.8, 0.6, 0.6>,
    <0, 0.6, 1.2>, <0.6, 1.4, 1.2>, <1.2, 1.4, 1.2>, <1.8, 0.6, 1.2>,
    <0, 0, 1.8>, <0.6, 0.8, 1.8>, <1.2, 0.8, 1.8>, <1.8, 0, 1.8>
    translate <1.6, -0.5, -1.6>
    pigment { color rgb <0.5, 0.9, 0.5> } finish { phong 0.8 phong_size 30 } }
