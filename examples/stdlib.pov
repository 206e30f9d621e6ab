// stdlib.pov: a tour of the standard include files.
//
// Concept: named materials. POV-Ray scenes rarely spell out every colour and finish; they
// include colors.inc, finish.inc, metals.inc, glass.inc, textures.inc and ior.inc and use
// the names. snell ships its own versions of those files (stdlib/), with the same names and
// values, so this scene renders alike in both programs.
// Back row: the gold, chrome, copper and brass textures of metals.inc, from soft (finish A)
// to hard (finish E), reflecting everything around them. Front row: glass from glass.inc
// (Col_Glass_* colours, F_Glass5 finish) with indices from ior.inc (crown glass, flint glass,
// diamond), and textures.inc's Ruby_Glass. The floor uses colors.inc's greys and
// finish.inc's Dull.
//
// Render:  snell render examples/stdlib.pov -o stdlib.png
//          povray +Iexamples/stdlib.pov   (POV-Ray uses its own include files, same values)

#version 3.7;

#include "colors.inc"
#include "finish.inc"
#include "metals.inc"
#include "glass.inc"
#include "textures.inc"
#include "ior.inc"

global_settings { assumed_gamma 1.0 max_trace_level 10 }

camera {
    location <0, 3.2, -7>
    look_at  <0, 0.6, 0.5>
    angle 45
}

light_source { <-5, 9, -6> color White }
light_source { <6, 5, -4> color Gray40 }

background { color SkyBlue }

plane {
    y, 0
    pigment { checker color Gray80 color Gray30 scale 0.75 }
    finish { Dull }
}
// A wall behind, for the metals to reflect.
plane {
    z, 4
    pigment { checker color MediumWood color DarkBrown scale 1.5 }
    finish { Dull }
}

// ---- Metals ----------------------------------------------------------------------------
sphere { <-2.4, 0.6, 1.5>, 0.6 texture { T_Gold_1B } }
sphere { <-0.8, 0.6, 1.5>, 0.6 texture { T_Chrome_3C } }
sphere { < 0.8, 0.6, 1.5>, 0.6 texture { T_Copper_4D } }
sphere { < 2.4, 0.6, 1.5>, 0.6 texture { T_Brass_3E } }

// ---- Glass -----------------------------------------------------------------------------
sphere {
    <-2.4, 0.5, -0.5>, 0.5
    pigment { Col_Glass_Clear } finish { F_Glass5 }
    interior { ior iorCrownGlass }
}
sphere {
    <-0.8, 0.5, -0.5>, 0.5
    pigment { Col_Glass_Bluish } finish { F_Glass5 }
    interior { ior iorFlintGlass }
}
sphere {
    <0.8, 0.5, -0.5>, 0.5
    pigment { Col_Glass_General } finish { F_Glass7 }
    interior { ior iorDiamond }
}
sphere {
    <2.4, 0.5, -0.5>, 0.5
    texture { Ruby_Glass }
    interior { Glass_Interior }
}
