// fresnel_grazing: Fresnel reflection at grazing angles. A black dielectric floor (a plane
// with interior ior 1.5 and reflection { 0, 1 fresnel on }) reflects a striped wall: almost
// nothing near the camera, where the view is steep (R about 4%), rising towards the
// horizon, where the view grazes the surface (R tends to 1). A black glossy sphere shows
// the same ramp from its centre to its silhouette.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0.6, 0> angle 50 }
light_source { <-3, 5, -5> color rgb 1 }
background { color rgb <0.6, 0.75, 1> }
plane {
    y, 0
    pigment { color rgb 0.02 }
    finish { ambient 0 diffuse 0.2 reflection { 0, 1 fresnel on } }
    interior { ior 1.5 }
}
plane {
    z, 8
    pigment { checker color rgb <1, 0.9, 0.6> color rgb <0.9, 0.3, 0.2> scale <1.5, 20, 1> }
    finish { ambient 0.6 diffuse 0.4 }
}
sphere {
    <1.2, 0.7, 0>, 0.7
    pigment { color rgb 0.02 }
    finish { ambient 0 diffuse 0.2 reflection { 0, 1 fresnel on } }
    interior { ior 1.5 }
}
