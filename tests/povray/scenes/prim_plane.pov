// prim_plane: a tilted plane alone, seen up to its horizon. Checks the ray-plane solution
// and the point light's cosine falloff across the plane; the plane's normal is not an axis.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0, 0> angle 60 }
light_source { <1, 3, -1> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane {
    <0.2, 1, -0.1>, -0.5
    pigment { color rgb <0.85, 0.8, 0.6> }
    finish { ambient 0.1 diffuse 0.8 }
}
