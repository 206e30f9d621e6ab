// csg_coincident_hole: a tile with a square hole cut by a box of exactly the same height:
// difference { box { <-1, 0, -1>, <1, 0.4, 1> } box { <-0.5, 0, -0.5>, <0.5, 0.4, 0.5> } }.
// The cutter's top and bottom faces coincide with the tile's. The tile is orange, the cutter
// green (a CSG member's texture colours the surfaces it contributes: the walls of the hole).
// As a regularized set operation the hole goes right through: snell shows the green walls
// and the checkered floor through the hole.
// POV-Ray 3.7 closes the hole with a green film at the top (and at the bottom, speckled
// when seen from below). The film is green, so it is the cutter's face: POV-Ray counts a
// point on a box's boundary as inside the box, so the tile's top face over the hole is
// dropped (it lies "inside" the cutter) while the cutter's coincident top face is kept (it
// lies "inside" the tile) and is drawn with the cutter's texture. A cutter 0.0001 taller
// opens the top in POV-Ray; the bottom film then shows through the hole.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3, -3.2> look_at <0, 0, 0> angle 45 }
light_source { <-3, 6, -4> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane {
    y, -0.5
    pigment { checker color rgb 0.9 color rgb 0.3 scale 0.25 }
    finish { ambient 0.2 diffuse 0.7 }
}
difference {
    box { <-1, 0, -1>, <1, 0.4, 1> pigment { color rgb <0.9, 0.6, 0.3> } }
    box { <-0.5, 0, -0.5>, <0.5, 0.4, 0.5> pigment { color rgb <0.2, 0.8, 0.3> } }
    finish { ambient 0.1 diffuse 0.7 }
}
