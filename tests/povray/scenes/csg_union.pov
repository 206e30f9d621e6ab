// csg_union: an opaque union of a box, a sphere and a cylinder that overlap, with one
// texture for the whole union. Checks that the nearest hit over all members wins and that
// the members shadow each other.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.2, 0> angle 45 }
light_source { <-4, 6, -3> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
union {
    box { <-1, -0.5, -0.5>, <0.3, 0.3, 0.5> }
    sphere { <0.4, 0.3, 0>, 0.7 }
    cylinder { <-0.6, -0.5, -0.8>, <-0.6, 1.2, 0.2>, 0.25 }
    rotate 20 * y
    pigment { color rgb <0.9, 0.6, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 40 }
}
