// camera_orthographic: an orthographic camera aimed with look_at from above and to the side,
// default right and up (POV-Ray then shows what the perspective camera shows at the look_at
// distance): parallel rays, so the row of equal spheres keeps its size into the distance and
// the checker's lines stay parallel.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <3, 4, -6> look_at <0, 0.5, 0> }
light_source { <-5, 10, -8> rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9, color rgb 0.3 } }
#for (I, 0, 4)
sphere { <-2 + I, 0.5, I * 1.5>, 0.5 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } }
#end
box { <-0.5, 0, -0.5>, <0.5, 1.5, 0.5> rotate 30 * y translate <1.5, 0, -1.5> pigment { rgb <0.3, 0.5, 0.9> } }
