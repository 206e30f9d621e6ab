// clip_objects: clipped_by keeps a surface only inside the clipping objects, so a clipped
// solid is open: a sphere cut by a box shows its inside (back faces, normals flipped to
// face the ray), a box clipped by two spheres (their intersection), a torus cut by a plane,
// and clipped_by { bounded_by } on a cylinder. Transforms after clipped_by move both.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.4, 0> angle 55 }
light_source { <-4, 7, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, -0.8 pigment { color rgb 0.6 } }
sphere { 0, 1
    clipped_by { box { <-2, -2, -2>, <2, 0.5, 0.3> } }
    rotate <0, 30, 0> translate <-2, 0.2, 0.5>
    pigment { color rgb <0.9, 0.5, 0.2> }
    finish { phong 0.5 }
}
box { -0.8, 0.8
    clipped_by { sphere { <0.3, 0, 0>, 1 } sphere { <-0.3, 0, 0>, 1 } }
    rotate <20, 30, 0> translate <0.2, 0.2, 0.5>
    pigment { color rgb <0.3, 0.8, 0.4> }
}
torus { 0.7, 0.25
    clipped_by { plane { z, 0.2 } }
    rotate <-60, 0, 0> translate <2.1, 0.2, 0>
    pigment { color rgb <0.4, 0.5, 0.95> }
}
cylinder { <0, -0.8, 0>, <0, 1.2, 0>, 0.4
    bounded_by { sphere { <0, 0.2, 0>, 0.8 } }
    clipped_by { bounded_by }
    translate <0.3, 0, -1.5>
    pigment { color rgb <0.9, 0.8, 0.3> }
}
