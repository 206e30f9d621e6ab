// iso_thin_shell: a thin, steep shell (half thickness 0.012, gradient 12) with a band cut out,
// on a floor. POV-Ray needs max_gradient >= 12 to find it; at its default (1.1) it shows holes.
// snell's certified default needs no max_gradient. tests/povray/run_beyond.cmake renders it
// with POV-Ray at MaxGradient=40 (the reference) and at the default, and snell at its default.
#version 3.7;
#ifndef (MaxGradient) #declare MaxGradient = 1.1; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -3.6> look_at <0, 0.1, 0> angle 42 }
light_source { <-3, 5, -4> color rgb 1 }
background { color rgb <0.15, 0.2, 0.3> }
isosurface {
    function { 12 * abs(sqrt(x * x + y * y + z * z) - 0.9) - 0.15 + max(0, 6 * (0.25 - abs(y + 0.2 * x))) }
    contained_by { box { -1, 1 } }
    max_gradient MaxGradient
    accuracy 0.0001
    pigment { color rgb <0.95, 0.7, 0.3> }
    finish { ambient 0.15 diffuse 0.7 phong 0.4 }
    rotate <0, -25, 10>
}
plane { y, -1 pigment { color rgb 0.6 } }
