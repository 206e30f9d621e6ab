// snell standard library: finish.inc
//
// snell's own version of POV-Ray's finish.inc: a few basic named finishes with the same
// identifiers and values as POV-Ray 3.7, so scenes that include "finish.inc" look the same in
// both programs. Every item a finish does not name keeps POV-Ray's default (ambient 0.1,
// diffuse 0.6, ...).
//
// Not provided: nothing; every finish of POV-Ray's file is here.

#ifndef (Finish_Inc_Temp)
#declare Finish_Inc_Temp = 1;

#ifdef (View_POV_Include_Stack)
    #debug "including finish.inc\n"
#end

// Specular (Blinn-style) highlights: the smaller the roughness, the tighter the highlight.
#declare Dull         = finish { specular 0.5 roughness 0.15 }
#declare Shiny        = finish { specular 1   roughness 0.001 }
#declare Glossy       = finish { specular 1   roughness 0.0001 reflection 0.13 }

// Phong highlights: the larger phong_size, the tighter the highlight.
#declare Phong_Dull   = finish { phong 0.5 phong_size 1 }
#declare Phong_Shiny  = finish { phong 1   phong_size 200 }
#declare Phong_Glossy = finish { phong 1   phong_size 300 reflection 0.13 }

// Self-lit: shows its pigment at full strength whatever the lights do.
#declare Luminous     = finish { ambient 1 diffuse 0 }

// A perfect mirror: no light of its own, everything it shows is reflected.
#declare Mirror       = finish { ambient 0 diffuse 0 reflection 1 }

#end // Finish_Inc_Temp
