// snell standard library: textures.inc
//
// snell's own version of POV-Ray's textures.inc, reduced to what snell renders: textures
// made of a solid (possibly filtering) pigment and a finish, plus the named finishes and the
// glass and water interiors. Identifiers and values are POV-Ray 3.7's, so scenes using these
// names look the same in both programs. Like POV-Ray's, this file includes finish.inc.
//
// Glass textures here hold a filtering pigment and a finish; put them on an object together
// with `interior { Glass_Interior }` (ior 1.5) for refraction, as POV-Ray's M_* materials do.
//
// Not provided, because they need features snell does not have:
//   colour maps and patterns (marble, granite, agate, bozo, wood, gradient, clouds...):
//     Jade_Map Jade Red_Marble_Map Red_Marble White_Marble_Map White_Marble Blood_Marble_Map
//     Blood_Marble Blue_Agate_Map Blue_Agate Sapphire_Agate_Map Sapphire_Agate
//     Brown_Agate_Map Brown_Agate Pink_Granite_Map Pink_Granite PinkAlabaster
//     Blue_Sky_Map Blue_Sky Bright_Blue_Sky Blue_Sky2 Blue_Sky3 Blood_Sky Apocalypse Clouds
//     FBM_Clouds Shadow_Clouds Cherry_Wood Pine_Wood Dark_Wood Tan_Wood White_Wood Tom_Wood
//     DMFWood1 DMFWood2 DMFWood3 DMFWood4 DMFWood5 DMFWood6 DMFLightOak DMFDarkOak EMBWood1
//     Yellow_Pine Rosewood Sandalwood Brass_Valley Rust Cork Candy_Cane Peel Y_Gradient
//     X_Gradient Lightning_CMap1 Lightning1 Lightning_CMap2 Lightning2 Starfield
//   normals (bump patterns): Spun_Brass Brushed_Aluminum Rusty_Iron Water M_Water
//   material blocks: M_Glass M_Glass2 M_Glass3 M_Green_Glass M_NB_Glass M_NB_Old_Glass
//     M_NB_Winebottle_Glass M_NB_Beerbottle_Glass M_Ruby_Glass M_Dark_Green_Glass
//     M_Yellow_Glass M_Orange_Glass M_Vicks_Bottle_Glass
//   pattern macros (functions, warps, pigment maps):
//     Irregular_Bricks_Ptrn() Hex_Tiles_Ptrn() Tiles_Ptrn() Star_Ptrn()

#ifndef (Textures_Inc_Temp)
#declare Textures_Inc_Temp = 1;

#include "finish.inc"

#ifdef (View_POV_Include_Stack)
    #debug "including textures.inc\n"
#end

// ======================================================================================
// Glass
// ======================================================================================

#declare Glass_Finish = finish {
    ambient 0 diffuse 0
    specular 1 roughness 0.001
    reflection 0.1
}
#declare Glass_Interior = interior { ior 1.5 }

#declare Glass = texture {
    pigment { rgbf <1.0, 1.0, 1.0, 0.7> }
    finish { Glass_Finish }
}

// Clear and strongly reflecting: closer to acrylic than to glass.
#declare Glass2 = texture {
    pigment { rgbf <1, 1, 1, 1> }
    finish {
        ambient 0 diffuse 0
        phong 0.3 phong_size 60
        reflection 0.5
    }
}

// Lead crystal.
#declare Glass3 = texture {
    pigment { rgbf <0.98, 0.98, 0.98, 0.9> }
    finish {
        ambient 0.1 diffuse 0.1
        specular 0.8 roughness 0.0003
        phong 1 phong_size 400
        reflection 0.1
    }
}
#declare Green_Glass = texture { Glass3 pigment { rgbf <0.8, 1, 0.95, 0.9> } }

// Norm Bowler's glass and its tinted variants: each is NBglass with another pigment.
#declare NBglass = texture {
    pigment { rgbf <0.98, 1.0, 0.99, 0.75> }
    finish {
        ambient 0.1 diffuse 0.1
        specular 1 roughness 0.001
        reflection 0.25
    }
}
#declare NBoldglass         = texture { NBglass pigment { rgbf <0.8, 0.9, 0.85, 0.85> } }
#declare NBwinebottle       = texture { NBglass pigment { rgbf <0.4, 0.72, 0.4, 0.6> } }
#declare NBbeerbottle       = texture { NBglass pigment { rgbf <0.7, 0.5, 0.1, 0.6> } }
#declare Ruby_Glass         = texture { NBglass pigment { rgbf <0.9, 0.1, 0.2, 0.8> } }
#declare Dark_Green_Glass   = texture { NBglass pigment { rgbf <0.1, 0.7, 0.8, 0.8> } }
#declare Yellow_Glass       = texture { NBglass pigment { rgbf <0.8, 0.8, 0.2, 0.8> } }
#declare Orange_Glass       = texture { NBglass pigment { rgbf <1.0, 0.5, 0.0, 0.8> } }
#declare Vicks_Bottle_Glass = texture { NBglass pigment { rgbf <0.1, 0.15, 0.5, 0.9> } }

// ======================================================================================
// Metals
// ======================================================================================

#declare Metal = finish {
    metallic
    ambient 0.2 diffuse 0.7 brilliance 6
    phong 0.75 phong_size 80
    reflection 0.25
}

#declare Chrome_Texture = texture {
    pigment { rgb <0.658824, 0.658824, 0.658824> }
    finish {
        ambient 0.3 diffuse 0.7 brilliance 8
        specular 0.8 roughness 0.1
        reflection 0.15
    }
}
#declare Brass_Texture  = texture { pigment { rgb <0.71, 0.65, 0.26> } finish { Metal } }
#declare Gold_Texture   = texture { pigment { rgb <0.85, 0.85, 0.10> } finish { Metal } }
#declare Bronze_Texture = texture { pigment { rgb <0.55, 0.47, 0.14> } finish { Metal } }
#declare Copper_Texture = texture { pigment { rgb <0.72, 0.45, 0.20> } finish { Metal } }
#declare Silver_Texture = texture { pigment { rgb <0.90, 0.91, 0.98> } finish { Metal } }

// The preferred names of the textures above.
#declare Chrome_Metal = texture { Chrome_Texture }
#declare Brass_Metal  = texture { Brass_Texture }
#declare Bronze_Metal = texture { Bronze_Texture }
#declare Gold_Metal   = texture { Gold_Texture }
#declare Silver_Metal = texture { Silver_Texture }
#declare Copper_Metal = texture { Copper_Texture }

// Strongly reflecting metals.
#declare Polished_Chrome = texture {
    pigment { rgb <0.2, 0.2, 0.2> }
    finish {
        ambient 0.1 diffuse 0.7 brilliance 6.0
        phong 0.8 phong_size 120
        reflection 0.6
    }
}
#declare Polished_Brass = texture {
    pigment { rgb <0.578, 0.422, 0.195> }
    finish {
        metallic
        ambient 0.1 diffuse 0.8 brilliance 6.0
        phong 0.8 phong_size 120
        reflection 0.4
    }
}

// Matte military brass: no reflection, a very broad highlight.
#declare New_Brass = texture {
    pigment { rgb <0.70, 0.56, 0.37> }
    finish {
        ambient 0.35 diffuse 1.0 brilliance 15
        phong 0.41 phong_size 5
    }
}

#declare SilverFinish = finish {
    metallic
    ambient 0.25 diffuse 0.65 brilliance 6
    phong 1 phong_size 100
    reflection 0.45
}
#declare Silver1_Colour = rgb <0.94, 0.93, 0.83>;
#declare Silver2_Colour = rgb <0.94, 0.93, 0.86>;
#declare Silver3_Colour = rgb <0.94, 0.93, 0.90>;
#declare Silver1 = texture { pigment { Silver1_Colour } finish { SilverFinish } }
#declare Silver2 = texture { pigment { Silver2_Colour } finish { SilverFinish } }
#declare Silver3 = texture { pigment { Silver3_Colour } finish { SilverFinish } }

#declare Soft_Silver = texture {
    pigment { Silver1_Colour }
    finish {
        metallic
        ambient 0.2 diffuse 0.35 brilliance 1.5
        specular 0.85 roughness 0.01
        reflection 0.45
    }
}

#declare Metallic_Finish = finish {
    metallic
    ambient 0.1 diffuse 0.65 brilliance 1.5
    specular 0.85 roughness 0.01
    reflection 0.45
}
#declare New_Penny     = texture { pigment { rgb <0.6, 0.45, 0.4> }   finish { Metallic_Finish } }
#declare Tinny_Brass   = texture { pigment { rgb <0.70, 0.56, 0.37> } finish { Metallic_Finish } }
#declare Gold_Nugget   = texture { pigment { rgb <0.5, 0.35, 0.25> }  finish { Metallic_Finish } }
#declare Aluminum      = texture { pigment { rgb <0.55, 0.5, 0.45> }  finish { Metallic_Finish } }
#declare Bright_Bronze = texture { pigment { rgb <0.36, 0.28, 0.20> } finish { Metallic_Finish } }

// ======================================================================================
// Water (only the interior: POV-Ray's Water texture needs a ripples normal)
// ======================================================================================

#declare Water_Int = interior { ior 1.33 }

#end // Textures_Inc_Temp
