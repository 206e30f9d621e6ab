// prim_cylinder_open: an open cylinder (no end caps) tilted towards the camera, so its inside
// shows through the open end. Checks that both roots of the quadratic are used and that the
// inside surface is shaded with the normal facing the viewer.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
cylinder {
    <0, -1, 0>, <0, 1, 0>, 0.8
    open
    rotate <-40, 0, 20>
    pigment { color rgb <0.4, 0.85, 0.4> }
    finish { ambient 0.15 diffuse 0.7 }
}
