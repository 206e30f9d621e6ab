// checker_sphere: a 3D checker on spheres. The pattern is solid: the sphere cuts through
// unit cubes of alternating colour. Left: checker scaled 0.3; right: scaled 0.25 and rotated
// <30, 20, 0>, with the sphere itself moved (the texture moves with the object when the
// object is transformed after the texture).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 5, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
sphere {
    <-1.1, 0, 0>, 0.9
    pigment { checker color rgb <0.9, 0.2, 0.2> color rgb <1, 1, 0.9> scale 0.3 }
    finish { ambient 0.15 diffuse 0.7 }
}
sphere {
    0, 0.9
    pigment { checker color rgb <0.2, 0.4, 0.9> color rgb <1, 1, 0.9> scale 0.25 rotate <30, 20, 0> }
    finish { ambient 0.15 diffuse 0.7 }
    rotate 40 * y
    translate <1.1, 0, 0>
}
