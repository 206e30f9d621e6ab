// combo_whitted: the Whitted scene in miniature, all features together: a mirror sphere and
// a glass sphere with Fresnel reflection and conserve_energy over a checkered floor, two
// lights (one coloured), shadows through glass, a wall closing the view.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0.3, 1.8, -6> look_at <0, 0.8, 0> angle 48 }
light_source { <-6, 9, -5> color rgb <1, 0.95, 0.9> }
light_source { <7, 5, -6> color rgb <0.3, 0.35, 0.5> }
background { color rgb <0.38, 0.58, 0.92> }
plane {
    y, 0
    pigment { checker color rgb <0.85, 0.12, 0.06> color rgb <0.95, 0.82, 0.18> }
    finish { ambient 0.12 diffuse 0.8 }
}
plane {
    z, 6
    pigment { color rgb <0.5, 0.6, 0.8> }
    finish { ambient 0.4 diffuse 0.5 }
}
sphere {
    <-1.1, 1.1, 1.5>, 1.1
    pigment { color rgb <0.85, 0.88, 0.9> }
    finish { ambient 0 diffuse 0.05 phong 0.9 phong_size 300 reflection 0.85 }
}
sphere {
    <1.0, 0.8, -0.4>, 0.8
    pigment { color rgbf <0.96, 0.98, 1, 0.92> }
    finish { ambient 0 diffuse 0 specular 0.9 roughness 0.001
             reflection { 0, 1 fresnel on } conserve_energy }
    interior { ior 1.5 }
}
