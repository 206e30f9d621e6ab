// normal_patterns: one bump pattern per tile, lit from the upper left with a phong highlight so
// the perturbed normal shows: bumps, dents, wrinkles, ripples, waves (their own bump formulas),
// gradient, marble with turbulence, granite, bozo and leopard as height fields (POV-Ray's
// sampled gradient), a slope_map shaping gradient y into a triangle wave, and bumps under a
// non-uniform scale and a rotation (the normal maps through the inverse transpose).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -10> look_at <0, 0, 0> angle 25 }
light_source { <-5, 8, -10> rgb 1 }
#declare F = finish { ambient 0.1 diffuse 0.8 phong 0.6 phong_size 30 }
#macro Tile(I, J, N)
box { <-0.5, -0.5, 0>, <0.5, 0.5, 0.1> pigment { rgb <0.9, 0.8, 0.6> } finish { F } normal { N } translate <I * 1.1 - 1.65, 1.1 - J * 1.1, 0> }
#end
Tile(0, 0, normal { bumps 0.8 scale 0.1 })
Tile(1, 0, normal { dents 1.5 scale 0.2 })
Tile(2, 0, normal { wrinkles 1 scale 0.2 })
Tile(3, 0, normal { ripples 0.8 scale 0.3 })
Tile(0, 1, normal { waves 0.8 scale 0.3 })
Tile(1, 1, normal { gradient x 1 scale 0.2 })
Tile(2, 1, normal { marble 0.8 turbulence 0.5 scale 0.5 })
Tile(3, 1, normal { granite 0.6 scale 0.6 })
Tile(0, 2, normal { bozo 1 scale 0.1 })
Tile(1, 2, normal { leopard 1 scale 0.05 })
Tile(2, 2, normal { gradient y slope_map { [0 <0, 1>] [0.5 <1, 1>] [0.5 <1, -1>] [1 <0, -1>] } scale 0.25 })
Tile(3, 2, normal { bumps 0.5 scale <0.1, 0.3, 0.1> rotate 30*z })
