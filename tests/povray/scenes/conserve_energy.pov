// conserve_energy: transparent and reflective spheres, without (left) and with (right)
// conserve_energy. With it, the light transmitted through the filter is reduced by the
// reflected share, so the sphere on the right is darker where it reflects more (Fresnel
// rim) and never brighter than its surroundings allow. Shadows ignore conserve_energy.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.2, -5> look_at <0, 0.5, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.4, 0.6, 0.9> }
plane {
    y, 0
    pigment { checker color rgb 0.9 color rgb 0.3 scale 0.5 }
    finish { ambient 0.2 diffuse 0.7 }
}
plane {
    z, 3
    pigment { checker color rgb <0.9, 0.3, 0.2> color rgb <1, 1, 0.9> scale 0.5 }
    finish { ambient 0.4 diffuse 0.5 }
}
sphere {
    <-1.1, 0.8, 0>, 0.8
    pigment { color rgbf <0.9, 1, 0.9, 0.9> }
    finish { ambient 0 diffuse 0 reflection { 0.1, 1 fresnel on } }
    interior { ior 1.5 }
}
sphere {
    <1.1, 0.8, 0>, 0.8
    pigment { color rgbf <0.9, 1, 0.9, 0.9> }
    finish { ambient 0 diffuse 0 reflection { 0.1, 1 fresnel on } conserve_energy }
    interior { ior 1.5 }
}
