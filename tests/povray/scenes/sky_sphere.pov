// sky_sphere: a gradient sky (scaled and translated onto the upper half, as the manual's
// example) under a layer of bozo clouds whose colour map transmits, rotated with the sky, with
// emission; a mirror sphere shows the sky all around (reflected rays that miss see it too),
// a ground plane hides the lower half.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 1.4, 0> angle 60 }
light_source { <-10, 20, -10> rgb 1 }
sky_sphere {
  pigment { gradient y color_map { [0.5 rgb <0.6, 0.7, 1>] [1 rgb <0.05, 0.1, 0.5>] } scale 2 translate -1 }
  pigment { bozo turbulence 0.4 color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbt <1, 1, 1, 1>] [0.8 rgbt <1, 0.95, 0.9, 0.2>] [1 rgb 1] } scale <0.3, 0.1, 0.3> }
  rotate <0, 30, 10>
  emission rgb <1, 0.95, 0.9>
}
plane { y, 0 pigment { rgb <0.4, 0.35, 0.3> } }
sphere { <0, 1.2, 0>, 1 pigment { rgb 0.1 } finish { reflection 0.9 phong 1 } }
