// xform_rotate_scale_translate: the same box under rotate, scale and translate in different
// orders. POV-Ray applies modifiers in the order written, each in world axes, so
// "rotate then translate" and "translate then rotate" put the box in different places.
// Left: rotate 45*z then translate; middle: scale <1.5, 0.5, 1> then rotate 30*y then
// translate; right: translate then rotate -30*z (the box swings around the origin).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -7> look_at <0, 0.3, 0> angle 50 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
#declare B = box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> }
object {
    B
    rotate 45 * z
    translate <-2, 0.5, 0>
    pigment { color rgb <0.9, 0.4, 0.3> }
}
object {
    B
    scale <1.5, 0.5, 1>
    rotate 30 * y
    translate <0, -0.5, 0>
    pigment { color rgb <0.4, 0.9, 0.4> }
}
object {
    B
    translate <2.2, 0, 0>
    rotate -30 * z
    pigment { color rgb <0.4, 0.5, 0.95> }
}
