// csg_nested: the classic CSG solid, nested three levels deep: the intersection of a cube
// and a sphere, minus the union of three cylinders along the axes, with a merge of two
// small spheres added in the middle. Checks interval classification through nested
// operations and transforms at several levels.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -5> look_at <0, 0, 0> angle 40 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
union {
    difference {
        intersection {
            box { <-0.8, -0.8, -0.8>, <0.8, 0.8, 0.8> }
            sphere { 0, 1.05 }
        }
        union {
            cylinder { <-1, 0, 0>, <1, 0, 0>, 0.45 }
            cylinder { <0, -1, 0>, <0, 1, 0>, 0.45 }
            cylinder { <0, 0, -1>, <0, 0, 1>, 0.45 }
        }
        pigment { color rgb <0.9, 0.5, 0.3> }
    }
    merge {
        sphere { <-0.12, 0, 0>, 0.2 }
        sphere { <0.12, 0, 0>, 0.2 }
        rotate 30 * z
        pigment { color rgb <0.3, 0.6, 0.95> }
    }
    rotate <20, 35, 0>
    finish { ambient 0.1 diffuse 0.7 phong 0.4 phong_size 30 }
}
