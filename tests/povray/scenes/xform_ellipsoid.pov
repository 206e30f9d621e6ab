// xform_ellipsoid: a sphere scaled non-uniformly (<2, 0.6, 1>) and rotated: an ellipsoid.
// The diffuse shading and the phong highlight depend on the transformed normal, which must
// use the inverse transpose; the silhouette checks the ray transformed into object space.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 5, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
sphere {
    0, 1
    scale <2, 0.6, 1>
    rotate <0, 30, 25>
    pigment { color rgb <0.95, 0.5, 0.3> }
    finish { ambient 0.1 diffuse 0.7 phong 0.9 phong_size 80 }
}
