// checker_plane: a checker pigment on a plane, with the pigment scaled (<0.7, 1, 0.35>),
// rotated 30 degrees about y and translated, seen from above without a horizon. Checks
// the checker function (floor of the three coordinates, in the pigment's own space) and
// pigment transforms.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -3> look_at <0, 0, 0.3> angle 55 }
light_source { <-2, 6, -3> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane {
    y, 0
    pigment {
        checker color rgb <0.95, 0.9, 0.8> color rgb <0.2, 0.4, 0.3>
        scale <0.7, 1, 0.35>
        rotate 30 * y
        translate <0.2, 0, 0.1>
    }
    finish { ambient 0.2 diffuse 0.7 }
}
