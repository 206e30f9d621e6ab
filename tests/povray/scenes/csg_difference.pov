// csg_difference: a box minus a sphere and minus a cylinder drilled through it. The insides
// of the cuts are the cutters' surfaces with reversed normals, lit from inside the bite.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5> look_at <0, 0, 0> angle 40 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
difference {
    box { <-0.9, -0.7, -0.7>, <0.9, 0.7, 0.7> }
    sphere { <0.5, 0.5, -0.5>, 0.75 }
    cylinder { <-0.4, -1, 0>, <-0.4, 1, 0>, 0.3 }
    rotate 25 * y
    pigment { color rgb <0.95, 0.6, 0.25> }
    finish { ambient 0.1 diffuse 0.7 }
}
