// prim_cone: two closed cones, one to a point and one truncated (base and cap radius), tilted
// so a cap shows. Checks the cone quadratic, its normal (which leans along the axis) and the
// caps.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5.5> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
cone {
    <-1.1, -1, 0>, 0.8, <-1.1, 1, 0>, 0
    pigment { color rgb <0.7, 0.4, 0.9> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }
}
cone {
    <0, -0.9, 0>, 0.7, <0, 0.9, 0>, 0.3
    rotate -30 * x
    translate <1.1, 0, 0>
    pigment { color rgb <0.9, 0.4, 0.6> }
    finish { ambient 0.1 diffuse 0.7 phong 0.6 phong_size 40 }
}
