// layered_textures: several textures on one object, composited as POV-Ray does. Left sphere:
// a green phong base under a gradient layer from clear through a filtering yellow to a
// transmitting purple (lower layers filtered by the layers above, highlights of the lower
// layer filtered too). Middle sphere: a reflective base under a half-transmitting layer with
// its own bumps and reflection (each layer reflects unfiltered, with its own normal).
// Right: a declared layered texture on a glass-like sphere whose layers both transmit
// (refraction through all layers, shadows filtered by all of them on the floor).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0.2, 0> angle 50 }
light_source { <-3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, -1 pigment { checker rgb <0.8, 0.8, 0.7> rgb 0.3 } }
sphere { <-1.9, 0, 0>, 0.85
  texture { pigment { rgb <0.1, 0.6, 0.1> } finish { phong 0.8 } }
  texture { pigment { gradient x color_map { [0 rgbt <1, 1, 1, 1>] [0.5 rgbf <1, 0.8, 0, 0.8>] [1 rgbt <0.5, 0, 0.5, 0.3>] } scale 0.4 }
            finish { phong 0.4 phong_size 10 } } }
sphere { <0, 0, 0>, 0.85
  texture { pigment { rgb 0.1 } finish { reflection 0.5 } }
  texture { pigment { rgbt <0.9, 0.3, 0.1, 0.5> } finish { reflection 0.2 } normal { bumps 0.6 scale 0.15 } } }
#declare Glass2 = texture { pigment { rgbf <0.9, 0.9, 1, 0.9> } finish { phong 0.6 } }
                  texture { pigment { bozo color_map { [0 rgbt <1, 1, 1, 1>] [1 rgbf <1, 0.3, 0.3, 0.7>] } scale 0.3 } }
sphere { <1.9, 0, 0>, 0.85 texture { Glass2 } interior { ior 1.3 } }
