// blob_components: a blob of sphere and cylinder components with positive and negative
// strengths, the old `component` syntax, a component moved by its own transforms, threshold;
// beside it a blob in a CSG difference. The field is a piecewise quartic along each ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.2, 0> angle 45 }
light_source { <-4, 7, -5> color rgb 1 }
light_source { <5, 3, -4> color rgb 0.3 }
background { color rgb <0.2, 0.25, 0.3> }
blob {
    threshold 0.6
    sphere { <0, 0, 0>, 1, 1 }
    sphere { <0.9, 0.3, 0>, 0.8, strength 1 }
    sphere { <0.4, 0.9, -0.3>, 0.5, -1.5 }
    cylinder { <-1.2, -0.5, 0>, <-1.2, 1.0, 0.2>, 0.5, 1.2 }
    component 1, 0.7, <0.2, -0.8, -0.4>
    sphere { <0, 0, 0>, 0.6, 1 translate <1.1, -0.6, -0.2> }
    pigment { color rgb <0.9, 0.55, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 phong_size 50 }
    rotate y * 20
    translate x * -1.2
}
difference {
    blob {
        threshold 0.5
        cylinder { <-0.8, 0, 0>, <0.8, 0, 0>, 0.7, 1 }
        cylinder { <0, -0.8, 0>, <0, 0.8, 0>, 0.7, 1 }
        sphere { <0, 0, 0>, 0.9, 1.5 }
    }
    sphere { <0, 0.5, -0.6>, 0.4 }
    pigment { color rgb <0.4, 0.7, 0.9> }
    finish { ambient 0.1 diffuse 0.7 phong 0.5 }
    rotate <-20, 30, 0>
    translate x * 1.6
}
