// normal_reflect: bump normals feeding everything that reads the normal: a waves-and-turbulence
// reflective floor, a bumpy mirror-ish sphere, a glass sphere with ripples (refraction and
// reflection off the perturbed normal), a box whose texture (granite normal, non-uniform
// scale) is scaled inside the texture and then rotated with the object, the underside of a
// dented slab seen from below, and a small wrinkled mirror.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 6 }
camera { location <0, 2, -8> look_at <0, 0.3, 0> angle 40 }
light_source { <-6, 8, -6> rgb 1 }
light_source { <5, 3, -3> rgb 0.4 }
plane { y, -1 pigment { checker color rgb 0.9, color rgb 0.3 } finish { reflection 0.3 } normal { waves 0.4 scale 0.7 turbulence 0.3 } }
sphere { <-1.8, 0.2, 0>, 1 pigment { rgb <0.8, 0.2, 0.1> } finish { phong 0.8 reflection 0.4 } normal { bumps 0.6 scale 0.2 } }
sphere { <0.5, 0.2, 0.5>, 1 pigment { rgbf <0.9, 1, 0.9, 0.9> } finish { phong 1 reflection 0.1 } interior { ior 1.5 } normal { ripples 0.5 scale 0.3 } }
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6> texture { pigment { rgb <0.3, 0.5, 0.9> } finish { specular 0.6 } normal { granite 0.5 scale <0.3, 1, 0.3> } scale 1.2 } rotate <20, 35, 0> translate <2.3, 0.3, -1> }
// seen from below: the underside of a slab through a mirror
box { <-3, 2.6, -1>, <3, 2.7, 3> pigment { rgb 0.8 } normal { dents 2 scale 0.3 } }
sphere { <0, 1.2, -3>, 0.3 pigment { rgb 1 } finish { reflection 0.8 } normal { wrinkles 0.7 scale 0.1 } }
