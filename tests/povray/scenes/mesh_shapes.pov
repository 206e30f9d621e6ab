// mesh_shapes: triangles: a flat mesh (a pyramid) declared once and used three times under
// different transforms (shared triangles), a mesh2 octahedron with vertex normals (smooth
// shading across its faces), a standalone triangle and smooth_triangle, and a mesh with
// inside_vector cut out of a box (a solid in CSG).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.6, 0> angle 55 }
light_source { <-5, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { color rgb 0.7 } }
#declare Pyramid = mesh {
    triangle { <-0.5, 0, -0.5>, <0.5, 0, -0.5>, <0, 0.9, 0> }
    triangle { <0.5, 0, -0.5>, <0.5, 0, 0.5>, <0, 0.9, 0> }
    triangle { <0.5, 0, 0.5>, <-0.5, 0, 0.5>, <0, 0.9, 0> }
    triangle { <-0.5, 0, 0.5>, <-0.5, 0, -0.5>, <0, 0.9, 0> }
    triangle { <-0.5, 0, -0.5>, <0.5, 0, -0.5>, <0.5, 0, 0.5> }
    triangle { <-0.5, 0, -0.5>, <0.5, 0, 0.5>, <-0.5, 0, 0.5> }
}
object { Pyramid translate <-2.6, 0, 1> pigment { color rgb <0.9, 0.5, 0.2> } }
object { Pyramid scale <1, 1.6, 1> rotate <0, 30, 0> translate <-1.4, 0, 1.6>
    pigment { color rgb <0.9, 0.7, 0.2> } }
object { Pyramid rotate <0, 0, 180> translate <-2.1, 2.0, 2.5> pigment { color rgb <0.8, 0.4, 0.3> } }
mesh2 {
    vertex_vectors { 6, <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> }
    normal_vectors { 6, <1, 0, 0>, <-1, 0, 0>, <0, 1, 0>, <0, -1, 0>, <0, 0, 1>, <0, 0, -1> }
    face_indices { 8, <0, 2, 4>, <2, 1, 4>, <1, 3, 4>, <3, 0, 4>,
                      <0, 5, 2>, <2, 5, 1>, <1, 5, 3>, <3, 5, 0> }
    scale 0.7 rotate <0, 20, 0> translate <0.4, 0.8, 0.8>
    pigment { color rgb <0.3, 0.8, 0.4> }
    finish { phong 0.6 }
}
triangle { <1.8, 0, -0.5>, <3, 0, 0>, <2.4, 1.4, 0.3> pigment { color rgb <0.4, 0.5, 0.95> } }
smooth_triangle { <1.6, 0.2, -1.6>, <0, 1, -1>, <2.6, 0.2, -1.4>, <1, 1, -1>, <2.1, 1.2, -1.2>, <0, 1, 0>
    pigment { color rgb <0.9, 0.9, 0.4> } }
difference {
    box { <-1.4, 0, -2.2>, <0, 0.8, -1.2> }
    mesh {
        triangle { <-1.2, 0.3, -2.5>, <-0.2, 0.3, -2.5>, <-0.7, 1.2, -1.7> }
        triangle { <-0.2, 0.3, -2.5>, <-0.7, 0.3, -0.9>, <-0.7, 1.2, -1.7> }
        triangle { <-0.7, 0.3, -0.9>, <-1.2, 0.3, -2.5>, <-0.7, 1.2, -1.7> }
        triangle { <-1.2, 0.3, -2.5>, <-0.2, 0.3, -2.5>, <-0.7, 0.3, -0.9> }
        inside_vector <0, 0, 1>
    }
    pigment { color rgb <0.8, 0.3, 0.7> }
}
