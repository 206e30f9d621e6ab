// prim_torus_thin: thin tori (minor radii 0.03 and 0.01 against major radii 1 and 1.4) seen
// nearly edge-on, the hard case for a quartic solver: its roots come in close pairs and grazing
// rays give near-double roots. Checks for missing pixels and speckles along the rings.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -4> look_at <0, 0, 0> angle 50 }
light_source { <-3, 5, -4> color rgb 1 }
background { color rgb <0.15, 0.15, 0.2> }
torus {
    1, 0.03
    rotate <-8, 0, 5>
    pigment { color rgb <1, 0.8, 0.3> }
    finish { ambient 0.3 diffuse 0.7 }
}
torus {
    1.4, 0.01
    rotate <20, 0, -10>
    pigment { color rgb <0.4, 0.9, 1> }
    finish { ambient 0.3 diffuse 0.7 }
}
