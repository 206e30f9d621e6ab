// prim_sphere: one sphere alone. Checks the ray-sphere solution, the normal (diffuse shading
// and a phong highlight), the silhouette and the background.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -4> look_at <0, 0, 0> angle 45 }
light_source { <-3, 4, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
sphere {
    <0.2, 0, 0.3>, 1.1
    pigment { color rgb <0.9, 0.4, 0.2> }
    finish { ambient 0.1 diffuse 0.7 phong 0.8 phong_size 40 }
}
