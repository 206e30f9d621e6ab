// isosurface.pov: finding an implicit surface along a ray, and why POV-Ray needs max_gradient.
//
// An isosurface is the set f(x, y, z) = threshold of a function: here a thin shell around a
// sphere (half thickness 0.012) whose function changes 12 units per unit of distance, with a
// band cut out. A ray tracer cannot solve f(ray(t)) = 0 in closed form; it has to search t.
//
// POV-Ray's search assumes a Lipschitz bound, `max_gradient` (default 1.1): on a stretch of
// the ray with values f(a), f(b), the function cannot reach 0 if |f(a)| + |f(b)| exceeds
// max_gradient * (b - a), so the stretch is skipped. With the true gradient 12 and the
// default bound, whole parts of the shell are skipped: holes. The user must guess the bound.
//
// snell's default needs no guess: it evaluates f in interval arithmetic over the box swept by
// each stretch of the ray, which bounds every value f takes there. A stretch whose interval
// excludes 0 holds no surface; any other is halved, front half first, until a sign change is
// bracketed and refined. Compare:
//
//     snell render examples/isosurface.pov -o certified.png
//     snell render examples/isosurface.pov --isosurface-method pov -o pov.png
//     snell render examples/isosurface.pov --isosurface-method pov --declare MaxGradient=15 -o pov15.png
//     povray +Iexamples/isosurface.pov        (holes, as snell's pov method)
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
plane { y, -1 pigment { checker color rgb 0.7 color rgb 0.4 } }
