// pattern_noise: POV-Ray's noise-based patterns side by side, one tile each (ambient only, so
// only the pattern and its map show): bozo and spotted with their built-in maps, granite,
// agate (built-in map), marble and wood with turbulence and colour maps, wrinkles, dents,
// bumps as pigments, and a turbulence warp with octaves, omega and lambda; noise_generator 1.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 25 }
#declare Flat = finish { ambient 1 diffuse 0 }
#macro Tile(I, J, P)
box { <-0.5, -0.5, 0>, <0.5, 0.5, 0.1> pigment { P } finish { Flat } translate <I * 1.1 - 1.65, 1.1 - J * 1.1, 0> }
#end
#declare Map2 = color_map { [0 rgb <0.1, 0.1, 0.3>] [0.5 rgb <0.9, 0.8, 0.6>] [1 rgb <0.3, 0.1, 0.1>] }
Tile(0, 0, pigment { bozo scale 0.3 })
Tile(1, 0, pigment { spotted color_map { [0.3 rgb 0] [0.7 rgb <1, 0.5, 0>] } scale 0.2 })
Tile(2, 0, pigment { granite color_map { Map2 } scale 0.7 })
Tile(3, 0, pigment { agate scale 0.5 })
Tile(0, 1, pigment { marble turbulence 0.8 color_map { Map2 } scale 0.5 })
Tile(1, 1, pigment { wood turbulence 0.1 scale 0.1 rotate 30 * x })
Tile(2, 1, pigment { wrinkles color_map { [0 rgb 0] [1 rgb <0.4, 1, 0.6>] } scale 0.3 })
Tile(3, 1, pigment { dents color_map { Map2 } scale 0.2 })
Tile(0, 2, pigment { bumps scale 0.15 })
Tile(1, 2, pigment { gradient x turbulence <0.6, 0.3, 0> octaves 3 omega 0.7 lambda 2.5 color_map { Map2 } scale 0.5 })
Tile(2, 2, pigment { granite noise_generator 1 scale 0.8 })
Tile(3, 2, pigment { agate agate_turb 0.4 turbulence 0.3 scale 0.4 })
