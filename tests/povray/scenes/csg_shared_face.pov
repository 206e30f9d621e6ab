// csg_shared_face: two boxes sharing a face, in a union (left) and in a merge (right), each
// box with its own colour. Their top faces are coplanar and meet along a line: there must be
// no seam, gap or speckle there, and the shared internal face must not show.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -4.5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
union {
    box { <-0.6, -0.4, -0.6>, <0, 0.4, 0.6> pigment { color rgb <0.9, 0.5, 0.3> } }
    box { <0, -0.4, -0.6>, <0.6, 0.4, 0.6> pigment { color rgb <0.3, 0.6, 0.9> } }
    rotate 20 * y
    translate -1 * x
}
merge {
    box { <-0.6, -0.4, -0.6>, <0, 0.4, 0.6> pigment { color rgb <0.9, 0.5, 0.3> } }
    box { <0, -0.4, -0.6>, <0.6, 0.4, 0.6> pigment { color rgb <0.3, 0.6, 0.9> } }
    rotate 20 * y
    translate 1 * x
}
