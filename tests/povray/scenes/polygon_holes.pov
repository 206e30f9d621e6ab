// polygon_holes: polygons: a square with a triangular hole (two sub-polygons, even-odd), a
// star given by 2-vectors (in z = 0) turned to face the camera, and a tilted pentagon in a
// plane that is not an axis plane (its points in 3D), shadowing the floor.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 8, -6> color rgb 1 }
background { color rgb <0.2, 0.3, 0.4> }
plane { y, 0 pigment { color rgb 0.7 } }
polygon { 9, <-1, 0>, <1, 0>, <1, 2>, <-1, 2>, <-1, 0>, <-0.5, 0.5>, <0.5, 0.5>, <0, 1.5>, <-0.5, 0.5>
    rotate <0, 25, 0> translate <-2, 0.1, 1>
    pigment { color rgb <0.9, 0.5, 0.2> }
}
polygon { 11, <0, 1>, <0.22, 0.31>, <0.95, 0.31>, <0.36, -0.12>, <0.59, -0.81>, <0, -0.38>,
    <-0.59, -0.81>, <-0.36, -0.12>, <-0.95, 0.31>, <-0.22, 0.31>, <0, 1>
    scale 0.9 translate <0.3, 1.2, 0>
    pigment { color rgb <0.3, 0.8, 0.4> }
}
polygon { 6, <1.5, 0.3, -0.34>, <2.7, 0.5, 0.2>, <3.0, 1.3, 0.11>, <2.2, 1.8, -0.44>, <1.4, 1.1, -0.63>, <1.5, 0.3, -0.34>
    pigment { color rgb <0.4, 0.5, 0.95> }
}
