// light_spot: spotlights with POV-Ray's radius/falloff cubic edge, a tightness, a falloff
// inside the radius (a hard edge at the radius), a transformed spotlight (point_at moves with
// it), a parallel light whose shadows end at its own plane (the small sphere above it casts
// none), and a faded point light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 8, -9> look_at <0, 0, 0> angle 55 }
light_source { <-3, 5, -2> rgb <1, 0.9, 0.7> spotlight point_at <-3, 0, 0> radius 12 falloff 22 }
light_source { <3, 5, -2> rgb <0.7, 0.9, 1> spotlight point_at <3, 0, 0> radius 15 falloff 25 tightness 20 }
light_source { <0, 5, 0> rgb <0.8, 1, 0.8> spotlight point_at <0, 0, 0> radius 10 falloff 5 rotate 20 * x }
light_source { <0, 1, 0> rgb 0.25 parallel point_at <1, 0, 2> }
light_source { <0, 2, -4> rgb <1, 0.6, 0.6> fade_distance 1.5 fade_power 2 }
plane { y, 0 pigment { rgb 0.8 } finish { ambient 0.05 } }
sphere { <-3, 0.6, 0>, 0.6 pigment { rgb 1 } finish { phong 0.8 } }
box { <2.5, 0, -0.5>, <3.5, 1, 0.5> pigment { rgb 1 } }
sphere { <-1.5, 3, -3>, 0.3 pigment { rgb 1 } }
