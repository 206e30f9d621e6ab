// prim_disc_hole: a disc with a hole (a flat ring), tilted, with a sphere behind it seen
// through the hole and shadowed by the ring. Checks the radius and hole tests, and that a
// disc has no thickness (lit from the front, seen from the front).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 0, 0> angle 45 }
light_source { <-2, 4, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
disc {
    <0, 0, 0>, <0.2, 0.4, -1>, 1.3, 0.6
    pigment { color rgb <0.95, 0.55, 0.25> }
    finish { ambient 0.1 diffuse 0.7 }
}
sphere {
    <0.3, 0.1, 1.5>, 0.7
    pigment { color rgb <0.5, 0.6, 0.95> }
    finish { ambient 0.1 diffuse 0.7 }
}
