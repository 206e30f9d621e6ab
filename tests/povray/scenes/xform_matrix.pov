// xform_matrix: a general affine matrix (a shear plus a translation) on a box and on a
// sphere. The sheared sphere's highlight checks that normals are transformed by the inverse
// transpose of the matrix, not by the matrix itself.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
box {
    <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>
    matrix < 1,   0,   0,
             0.6, 1,   0,
             0,   0.3, 1,
            -1.3, 0,   0 >
    pigment { color rgb <0.9, 0.7, 0.3> }
    finish { phong 0.5 phong_size 30 }
}
sphere {
    0, 0.7
    matrix < 1,    0.4, 0,
             -0.5, 1,   0,
             0,    0,   1,
             1.2,  0,   0 >
    pigment { color rgb <0.5, 0.6, 0.95> }
    finish { phong 0.9 phong_size 60 }
}
