// converge.pov: the `snell converge` test scene. Silhouette edges (a sphere, a box) and a fine
// checker plane that aliases towards the back, so every sampling setting has error to remove.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.3, 2> angle 50 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.35, 0.55, 0.85> }
plane { y, 0 pigment { checker color rgb 0.95 color rgb 0.05 scale 0.25 } }
sphere { <-0.8, 0.6, 0.5>, 0.6 pigment { color rgb <0.9, 0.25, 0.15> } finish { phong 0.6 } }
box { <0.3, 0, 0>, <1.3, 0.8, 1> rotate y*30 pigment { color rgb <0.2, 0.7, 0.3> } }
