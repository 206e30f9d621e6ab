// prim_cone_open: an open truncated cone (no caps) tilted towards the camera: the inside
// shows through the wide end. Checks the back root of the cone and the inside normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 0, 0> angle 45 }
light_source { <-3, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
cone {
    <0, -1, 0>, 0.4, <0, 1, 0>, 1.0
    open
    rotate <-35, 0, -15>
    pigment { color rgb <0.3, 0.8, 0.8> }
    finish { ambient 0.15 diffuse 0.7 }
}
