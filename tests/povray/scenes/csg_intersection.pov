// csg_intersection: the intersection of a box and a sphere (a cube with rounded corners),
// rotated. Checks that only hits inside all members count and that each visible face keeps
// its own member's normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0, 0> angle 40 }
light_source { <-4, 6, -3> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
intersection {
    box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> }
    sphere { 0, 1.05 }
    rotate <15, 30, 0>
    pigment { color rgb <0.4, 0.7, 0.95> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 50 }
}
