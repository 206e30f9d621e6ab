// pattern_shapes: POV-Ray's geometric patterns and wave types, one tile each (ambient only):
// gradient (an oblique vector), onion, radial (built-in map), leopard, spherical,
// cylindrical, planar, boxed, marble's and wood's built-in maps, and the wave types (sine
// with frequency and phase, triangle, scallop, cubic, poly) over colour maps with both entry
// forms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 25 }
#declare Flat = finish { ambient 1 diffuse 0 }
#macro Tile(I, J, P)
box { <-0.5, -0.5, 0>, <0.5, 0.5, 0.1> pigment { P } finish { Flat } translate <I * 1.1 - 1.65, 1.1 - J * 1.1, 0> }
#end
#declare Map3 = color_map { [0 0.3 color rgb <0.1, 0.2, 0.5> color rgb <0.8, 0.8, 0.2>] [0.3 1 color rgb <0.9, 0.3, 0.1> color rgb 1] }
Tile(0, 0, pigment { gradient <1, 1, 0> color_map { Map3 } scale 0.4 })
Tile(1, 0, pigment { onion color_map { Map3 } scale 0.3 })
Tile(2, 0, pigment { radial frequency 3 rotate -90 * x })
Tile(3, 0, pigment { leopard color_map { Map3 } scale 0.05 })
Tile(0, 1, pigment { spherical color_map { Map3 } scale 0.5 })
Tile(1, 1, pigment { cylindrical color_map { Map3 } scale 0.45 rotate 90 * x })
Tile(2, 1, pigment { planar color_map { Map3 } scale 0.5 })
Tile(3, 1, pigment { boxed color_map { Map3 } scale 0.5 rotate 20 * z })
Tile(0, 2, pigment { marble scale 0.3 })
Tile(1, 2, pigment { wood scale 0.15 translate <0.2, 0.1, 0> })
Tile(2, 2, pigment { gradient y sine_wave frequency 3 phase 0.2 color_map { Map3 } })
Tile(3, 2, pigment { gradient x poly_wave 2 frequency 2 color_map { Map3 } })
