// primitives.pov: every primitive snell renders, each with its POV-Ray syntax.
//
// Concept: a ray tracer needs only one thing from a shape: the nearest intersection of a ray
// with it, and the surface normal there. Each primitive below has a closed-form solution:
//   plane     dot(p, n) = d: one linear equation
//   sphere    |p - c|^2 = r^2: a quadratic
//   box       three pairs of planes (the "slab" test)
//   cylinder  a quadratic in two coordinates, plus two end caps (left out with `open`)
//   cone      a quadratic (the radius varies along the axis), plus end caps
//   disc      a plane clipped to a ring (radius and hole radius)
//   torus     a quartic: up to four hits, solved numerically with care for grazing rays
// Back row, left to right: sphere, box, cylinder, open cylinder (its inside is visible),
// torus. Front row: cone to a point, truncated cone, open truncated cone, disc with a hole.
// The floor is the plane.
//
// Render:  snell render examples/primitives.pov -o primitives.png
//          povray +Iexamples/primitives.pov

#version 3.7;

global_settings { assumed_gamma 1.0 }

camera {
    location <0, 4.5, -7.5>
    look_at  <0, 0.5, 0.6>
    angle 50
}

light_source { <-5, 10, -6> color rgb 1 }
light_source { <6, 5, -5> color rgb 0.35 }

background { color rgb <0.6, 0.72, 0.9> }

plane {
    y, 0
    pigment { checker color rgb 0.9 color rgb 0.7 }
    finish { ambient 0.15 diffuse 0.75 }
}

#declare Paint = finish { ambient 0.12 diffuse 0.7 phong 0.6 phong_size 60 }

// ---- Back row --------------------------------------------------------------------------
sphere {
    <-3, 0.6, 2>, 0.6
    pigment { color rgb <0.9, 0.25, 0.2> } finish { Paint }
}
box {
    <-0.5, 0, -0.5>, <0.5, 1, 0.5>
    rotate 30 * y
    translate <-1.5, 0, 2>
    pigment { color rgb <0.95, 0.65, 0.2> } finish { Paint }
}
cylinder {
    <0, 0, 2>, <0, 1.2, 2>, 0.5
    pigment { color rgb <0.9, 0.9, 0.3> } finish { Paint }
}
cylinder {
    <0, 0, 0>, <0, 1.2, 0>, 0.5
    open
    rotate -25 * x
    translate <1.5, 0.25, 2>
    pigment { color rgb <0.35, 0.8, 0.35> } finish { Paint }
}
torus {
    0.55, 0.2
    rotate 60 * x
    translate <3, 0.75, 2>
    pigment { color rgb <0.3, 0.6, 0.95> } finish { Paint }
}

// ---- Front row -------------------------------------------------------------------------
cone {
    <-2.4, 0, 0>, 0.55, <-2.4, 1.3, 0>, 0
    pigment { color rgb <0.6, 0.35, 0.9> } finish { Paint }
}
cone {
    <-0.8, 0, 0>, 0.55, <-0.8, 1, 0>, 0.25
    pigment { color rgb <0.9, 0.4, 0.7> } finish { Paint }
}
cone {
    <0, 0, 0>, 0.55, <0, 1, 0>, 0.25
    open
    rotate -30 * x
    translate <0.8, 0.35, 0>
    pigment { color rgb <0.3, 0.85, 0.8> } finish { Paint }
}
disc {
    <2.4, 0.6, 0>, <0, 0.5, -1>, 0.6, 0.25
    pigment { color rgb <0.95, 0.5, 0.25> } finish { Paint }
}
