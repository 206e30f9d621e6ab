// csg.pov: constructive solid geometry: union, merge, intersection, difference, inverse.
//
// Concept: CSG combines solids by set operations on their insides. A ray tracer does it along
// each ray: it finds the intervals where the ray is inside each member and combines the
// intervals (union: either, intersection: all, difference: the first and none of the others).
// Back row, left to right:
//   union of two glass spheres: both spheres keep all their surfaces, so the inner walls
//     show as a lens-shaped surface inside the glass;
//   merge of the same spheres: the surfaces inside the other member are dropped, one clean
//     glass blob;
//   intersection of a sphere and a cube: a cube with rounded corners.
// Front row:
//   difference { cube sphere }: the cube with a spherical bite taken out;
//   intersection { cube sphere inverse }: the same shape, since difference { A B } is
//     intersection { A inverse B }, and `inverse` swaps inside and outside;
//   a tile with a square hole cut by a box of exactly the same height: the top and bottom
//     faces of the two boxes coincide. Rounding decides which box the top face belongs to;
//     POV-Ray 3.7 keeps a film over the hole there, snell treats the coincident face as a
//     regularized set operation and shows a clean hole.
//
// Render:  snell render examples/csg.pov -o csg.png
//          povray +Iexamples/csg.pov

#version 3.7;

global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera {
    location <0, 4.0, -6.2>
    look_at  <0, 0.5, 0.4>
    angle 54
}

light_source { <-4, 9, -5> color rgb 1 }
light_source { <5, 6, -6> color rgb 0.35 }

background { color rgb <0.65, 0.75, 0.9> }

plane {
    y, 0
    pigment { checker color rgb 0.9 color rgb 0.65 scale 0.5 }
    finish { ambient 0.15 diffuse 0.75 }
}

#declare Glass = texture {
    pigment { color rgbf <0.9, 0.95, 1, 0.95> }
    finish {
        ambient 0 diffuse 0
        specular 0.8 roughness 0.002
        reflection { 0, 1 fresnel on }
        conserve_energy
    }
}
#declare Solid = texture {
    pigment { color rgb <0.9, 0.55, 0.2> }
    finish { ambient 0.12 diffuse 0.7 phong 0.5 phong_size 60 }
}
#declare Solid2 = texture {
    pigment { color rgb <0.3, 0.55, 0.9> }
    finish { ambient 0.12 diffuse 0.7 phong 0.5 phong_size 60 }
}

#declare Cube = box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5> }
#declare Ball = sphere { <0.35, 0.35, -0.35>, 0.55 }

// ---- Back row --------------------------------------------------------------------------
union {
    sphere { <-0.35, 0, 0>, 0.6 }
    sphere { <0.35, 0, 0>, 0.6 }
    texture { Glass }
    interior { ior 1.5 }
    translate <-2.2, 0.6, 1.6>
}
merge {
    sphere { <-0.35, 0, 0>, 0.6 }
    sphere { <0.35, 0, 0>, 0.6 }
    texture { Glass }
    interior { ior 1.5 }
    translate <0, 0.6, 1.6>
}
intersection {
    object { Cube }
    sphere { 0, 0.68 }
    texture { Solid2 }
    rotate 30 * y
    translate <2.2, 0.5, 1.6>
}

// ---- Front row -------------------------------------------------------------------------
difference {
    object { Cube }
    object { Ball }
    texture { Solid }
    rotate 25 * y
    translate <-2.2, 0.5, -0.6>
}
intersection {
    object { Cube }
    object { Ball inverse }
    texture { Solid }
    rotate 25 * y
    translate <0, 0.5, -0.6>
}
// The hole has exactly the height of the tile: coincident top (y = 0.3) and bottom faces.
difference {
    box { <-0.6, 0, -0.6>, <0.6, 0.3, 0.6> }
    box { <-0.3, 0, -0.3>, <0.3, 0.3, 0.3> }
    texture { Solid2 }
    rotate 20 * y
    translate <2.2, 0.001, -0.6>
}
