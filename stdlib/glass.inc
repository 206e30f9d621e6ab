// snell standard library: glass.inc
//
// snell's own version of POV-Ray's glass.inc (which in POV-Ray 3.7 also pulls in
// glass_old.inc and consts.inc): glass colours, finishes, interiors and the old glass
// textures, with the same identifiers and values as POV-Ray 3.7.
//
// How glass works in both programs: the pigment's filter/transmit lets light through, the
// interior's ior bends it, and the finish adds the reflection (F_Glass5..8 use Fresnel
// reflection, which needs the ior of the interior). Typical use:
//     sphere { 0, 1
//         texture {pigment { Col_Glass_Clear } finish {F_Glass5 } }
//         interior { I_Glass }
//     }
//
// Differs from POV-Ray:
//   I_Glass1..I_Glass4 and I_Glass_Fade_Sqr1, I_Glass_Fade_Exp1..3 carry only their ior 1.5
//   here. POV-Ray's also darken light with the distance travelled inside (fade_distance /
//   fade_power, noted next to each); snell has no interior attenuation yet, so thick glass
//   with these interiors is clearer in snell than in POV-Ray.
//   POV-Ray marks T_Glass1..4 and the other old T_*_Glass textures `deprecated`; snell
//   declares them plainly.
//
// Not provided (they need features snell does not have):
//   I_Glass_Dispersion1, I_Glass_Dispersion2   (interior dispersion)
//   I_Glass_Caustics1, I_Glass_Caustics2       (interior caustics)
//   I_Glass_Exp(), I_Glass_Sqr()               (macros producing fade_distance interiors)

#ifndef (Glass_Inc_Temp)
#declare Glass_Inc_Temp = 1;

#ifdef (View_POV_Include_Stack)
    #debug "including glass.inc\n"
#end

#include "consts.inc"

// ======================================================================================
// Part of POV-Ray's glass_old.inc: the older finishes, interior and textures
// ======================================================================================

#declare I_Glass = interior { ior 1.5 }

#declare F_Glass1 = finish {
    ambient 0 diffuse 0
    specular 1 roughness 0.001
    reflection 0.1
}
#declare F_Glass2 = finish {
    ambient 0 diffuse 0
    phong 0.3 phong_size 60
    reflection 0.5
}
#declare F_Glass3 = finish {
    ambient 0.1 diffuse 0.1
    specular 0.8 roughness 0.003
    phong 1 phong_size 400
    reflection 0.1
}
#declare F_Glass4 = finish {
    ambient 0.1 diffuse 0.1
    specular 1 roughness 0.001
    reflection 0.25
}

// Old-style glass textures: a filtering pigment and one of the finishes above (add an
// interior such as I_Glass for refraction).
#declare T_Glass1 =
    texture { pigment { rgbf <1.0, 1.0, 1.0, 0.7> } finish { F_Glass1 } }
#declare T_Glass2 =
    texture { pigment { rgbf <1.0, 1.0, 1.0, 1.0> } finish { F_Glass2 } }
#declare T_Glass3 =
    texture { pigment { rgbf <0.98, 0.98, 0.98, 0.9> } finish { F_Glass3 } }
#declare T_Glass4 =
    texture { pigment { rgbf <0.98, 1.0, 0.99, 0.75> } finish { F_Glass4 } }
#declare T_Old_Glass =
    texture { pigment { rgbf <0.8, 0.9, 0.85, 0.85> } finish { F_Glass4 } }
#declare T_Winebottle_Glass =
    texture { pigment { rgbf <0.4, 0.72, 0.4, 0.6> } finish { F_Glass4 } }
#declare T_Beerbottle_Glass =
    texture { pigment { rgbf <0.7, 0.5, 0.1, 0.6> } finish { F_Glass4 } }
#declare T_Ruby_Glass =
    texture { pigment { rgbf <0.9, 0.1, 0.2, 0.8> } finish { F_Glass4 } }
#declare T_Green_Glass =
    texture { pigment { rgbf <0.8, 1, 0.95, 0.9> } finish { F_Glass3 } }
#declare T_Dark_Green_Glass =
    texture { pigment { rgbf <0.1, 0.7, 0.8, 0.8> } finish { F_Glass4 } }
#declare T_Yellow_Glass =
    texture { pigment { rgbf <0.8, 0.8, 0.2, 0.8> } finish { F_Glass4 } }
#declare T_Orange_Glass =
    texture { pigment { rgbf <1.0, 0.5, 0.0, 0.8> } finish { F_Glass4 } }
#declare T_Vicksbottle_Glass =
    texture { pigment { rgbf <0.1, 0.15, 0.5, 0.9> } finish { F_Glass4 } }

// ======================================================================================
// glass.inc proper
// ======================================================================================

// ---- Glass colours with filter (use as pigments of transparent objects) ---------------
#declare Col_Glass_Old         = rgbf <0.8, 0.9, 0.85, 0.85>;
#declare Col_Glass_Winebottle  = rgbf <0.4, 0.72, 0.4, 0.6>;
#declare Col_Glass_Beerbottle  = rgbf <0.7, 0.5, 0.1, 0.6>;
#declare Col_Glass_Ruby        = rgbf <0.9, 0.1, 0.2, 0.8>;
#declare Col_Glass_Green       = rgbf <0.8, 1, 0.95, 0.9>;
#declare Col_Glass_Dark_Green  = rgbf <0.1, 0.7, 0.8, 0.8>;
#declare Col_Glass_Yellow      = rgbf <0.8, 0.8, 0.2, 0.8>;
#declare Col_Glass_Orange      = rgbf <1.0, 0.5, 0.0, 0.8>;
#declare Col_Glass_Vicksbottle = rgbf <0.1, 0.15, 0.5, 0.9>;
#declare Col_Glass_Clear       = rgbf <1.0, 1.0, 1.0, 1.0>;
#declare Col_Glass_General     = rgbf <0.97, 0.99, 0.98, 0.9>;
#declare Col_Glass_Bluish      = rgbf <0.90, 0.94, 1.0, 0.8>;

// ---- The same glass tints as opaque colours (POV-Ray meant them for fade_color) -------
#declare Col_Winebottle  = rgb <0.4, 0.72, 0.4>;
#declare Col_Beerbottle  = rgb <0.7, 0.5, 0.1>;
#declare Col_Ruby        = rgb <0.9, 0.1, 0.2>;
#declare Col_Green       = rgb <0.8, 1, 0.95>;
#declare Col_Dark_Green  = rgb <0.1, 0.7, 0.8>;
#declare Col_Yellow      = rgb <0.8, 0.8, 0.2>;
#declare Col_Orange      = rgb <1.0, 0.5, 0.0>;
#declare Col_Vicksbottle = rgb <0.1, 0.15, 0.5>;

#declare Col_Red_01    = rgb <0.85, 0.10, 0.20>;
#declare Col_Red_02    = rgb <0.85, 0.35, 0.10>;
#declare Col_Red_03    = rgb <0.75, 0.20, 0.25>;
#declare Col_Red_04    = rgb <0.50, 0.10, 0.10>;
#declare Col_Green_01  = rgb <0.10, 0.85, 0.20>;
#declare Col_Green_02  = rgb <0.35, 0.85, 0.10>;
#declare Col_Green_03  = rgb <0.20, 0.75, 0.25>;
#declare Col_Green_04  = rgb <0.10, 0.50, 0.10>;
#declare Col_Blue_01   = rgb <0.35, 0.42, 0.85>;
#declare Col_Blue_02   = rgb <0.35, 0.65, 0.85>;
#declare Col_Blue_03   = rgb <0.35, 0.40, 0.75>;
#declare Col_Blue_04   = rgb <0.10, 0.10, 0.50>;
#declare Col_Yellow_01 = rgb <0.85, 0.85, 0.20>;
#declare Col_Yellow_02 = rgb <0.75, 0.78, 0.10>;
#declare Col_Yellow_03 = rgb <0.78, 0.75, 0.10>;
#declare Col_Yellow_04 = rgb <0.50, 0.50, 0.10>;

// ---- Gemstone colours ----------------------------------------------------------------
#declare Col_Amethyst_01   = rgb <0.4392, 0.1765, 0.3137>;
#declare Col_Amethyst_02   = rgb <0.5843, 0.3686, 0.4941>;
#declare Col_Amethyst_03   = rgb <0.6980, 0.5059, 0.6157>;
#declare Col_Amethyst_04   = rgb <0.9059, 0.7176, 0.8471>;
#declare Col_Amethyst_05   = rgb <0.8902, 0.4549, 0.7059>;
#declare Col_Amethyst_06   = rgb <0.4980, 0.2902, 0.4235>;

#declare Col_Apatite_01    = rgb <0.0549, 0.3451, 0.4314>;
#declare Col_Apatite_02    = rgb <0.2941, 0.5765, 0.5647>;
#declare Col_Apatite_03    = rgb <0.5176, 0.7333, 0.7020>;
#declare Col_Apatite_04    = rgb <0.3412, 0.5961, 0.4118>;
#declare Col_Apatite_05    = rgb <0.3647, 0.8196, 0.7451>;

#declare Col_Aquamarine_01 = rgb <0.5333, 0.6157, 0.6196>;
#declare Col_Aquamarine_02 = rgb <0.6627, 0.7020, 0.7255>;
#declare Col_Aquamarine_03 = rgb <0.7412, 0.8235, 0.8431>;
#declare Col_Aquamarine_04 = rgb <0.6039, 0.7216, 0.7882>;
#declare Col_Aquamarine_05 = rgb <0.5804, 0.7098, 0.7765>;
#declare Col_Aquamarine_06 = rgb <0.7255, 0.8510, 0.9176>;

#declare Col_Azurite_01    = rgb <0.2863, 0.3569, 0.7216>;
#declare Col_Azurite_02    = rgb <0.5333, 0.6549, 0.9059>;
#declare Col_Azurite_03    = rgb <0.3020, 0.3529, 0.6314>;
#declare Col_Azurite_04    = rgb <0.1137, 0.1569, 0.4471>;

#declare Col_Citrine_01    = rgb <0.3020, 0.2314, 0.1529>;
#declare Col_Citrine_02    = rgb <0.4667, 0.3804, 0.2980>;
#declare Col_Citrine_03    = rgb <0.5020, 0.4118, 0.3529>;

#declare Col_Emerald_01    = rgb <0.0471, 0.4000, 0.2549>;
#declare Col_Emerald_02    = rgb <0.2157, 0.6353, 0.4902>;
#declare Col_Emerald_03    = rgb <0.3216, 0.6627, 0.5961>;
#declare Col_Emerald_04    = rgb <0.1843, 0.4549, 0.3843>;
#declare Col_Emerald_05    = rgb <0.2863, 0.6431, 0.4431>;
#declare Col_Emerald_06    = rgb <0.2353, 0.5922, 0.3804>;
#declare Col_Emerald_07    = rgb <0.4392, 0.7725, 0.5804>;

#declare Col_Fluorite_01   = rgb <0.5098, 0.3294, 0.4039>;
#declare Col_Fluorite_02   = rgb <0.3020, 0.1569, 0.2431>;
#declare Col_Fluorite_03   = rgb <0.5098, 0.2902, 0.2745>;
#declare Col_Fluorite_04   = rgb <0.5373, 0.3098, 0.0902>;
#declare Col_Fluorite_05   = rgb <0.7020, 0.5529, 0.7294>;
#declare Col_Fluorite_06   = rgb <0.4745, 0.2627, 0.4824>;
#declare Col_Fluorite_07   = rgb <0.2314, 0.0784, 0.2902>;
#declare Col_Fluorite_08   = rgb <0.5804, 0.6235, 0.6745>;
#declare Col_Fluorite_09   = rgb <0.4392, 0.4745, 0.5333>;

#declare Col_Gypsum_01     = rgb <0.9020, 0.8824, 0.7882>;
#declare Col_Gypsum_02     = rgb <0.8039, 0.8667, 0.8157>;
#declare Col_Gypsum_03     = rgb <0.7098, 0.6863, 0.6000>;
#declare Col_Gypsum_04     = rgb <0.8275, 0.8078, 0.5765>;
#declare Col_Gypsum_05     = rgb <0.8196, 0.7373, 0.5294>;
#declare Col_Gypsum_06     = rgb <0.5961, 0.4941, 0.3020>;

#declare Col_Ruby_01       = rgb <0.4980, 0.0824, 0.2275>;
#declare Col_Ruby_02       = rgb <0.6235, 0.1490, 0.3137>;
#declare Col_Ruby_03       = rgb <0.7412, 0.3294, 0.4745>;
#declare Col_Ruby_04       = rgb <0.8039, 0.2039, 0.5569>;
#declare Col_Ruby_05       = rgb <0.5882, 0.1255, 0.4784>;

#declare Col_Sapphire_01   = rgb <0.2118, 0.3020, 0.4980>;
#declare Col_Sapphire_02   = rgb <0.0588, 0.2000, 0.5569>;
#declare Col_Sapphire_03   = rgb <0.0392, 0.2353, 0.5686>;

#declare Col_Topaz_01      = rgb <0.7333, 0.7451, 0.6980>;
#declare Col_Topaz_02      = rgb <0.5922, 0.6196, 0.5922>;
#declare Col_Topaz_03      = rgb <0.5922, 0.6157, 0.6510>;

#declare Col_Tourmaline_01 = rgb <0.3725, 0.4235, 0.2941>;
#declare Col_Tourmaline_02 = rgb <0.2745, 0.3490, 0.2235>;
#declare Col_Tourmaline_03 = rgb <0.2627, 0.2549, 0.1451>;
#declare Col_Tourmaline_04 = rgb <0.1333, 0.4706, 0.3412>;
#declare Col_Tourmaline_05 = rgb <0.0627, 0.2980, 0.2118>;
#declare Col_Tourmaline_06 = rgb <0.0196, 0.2706, 0.1961>;

#declare Col_Amber_01      = rgb <0.3725, 0.4235, 0.2941>;
#declare Col_Amber_02      = rgb <0.8941, 0.6863, 0.2902>;
#declare Col_Amber_03      = rgb <0.7412, 0.4235, 0.2588>;
#declare Col_Amber_04      = rgb <0.7059, 0.3961, 0.1216>;
#declare Col_Amber_05      = rgb <0.5647, 0.2392, 0.0745>;
#declare Col_Amber_06      = rgb <0.8157, 0.6549, 0.2392>;
#declare Col_Amber_07      = rgb <0.9882, 0.6941, 0.0431>;
#declare Col_Amber_08      = rgb <0.8549, 0.4706, 0.1294>;
#declare Col_Amber_09      = rgb <0.5294, 0.2431, 0.1529>;

// ---- Finishes for clear glass (F_Glass5..8 reflect by Fresnel's law: give the object an
// interior with an ior, or the Fresnel reflection is zero; conserve_energy takes the
// reflected share out of the transmitted light) --------------------------------------
#declare F_Glass5 = finish {
    ambient 0 diffuse 0
    specular 0.7 roughness 0.001
    reflection { 0.2, 1.0 fresnel on }
    conserve_energy
}
#declare F_Glass6 = finish {
    ambient 0 diffuse 0.1 brilliance 5
    specular 0.6 roughness 0.002
    reflection { 0.1, 1.0 fresnel on }
    conserve_energy
}
#declare F_Glass7 = finish {
    ambient 0 diffuse 0
    specular 0.9 roughness 0.001
    reflection { 0.0, 1.0 fresnel on }
    conserve_energy
}
#declare F_Glass8 = finish {
    ambient 0 diffuse 0.15 brilliance 4
    specular 0.6 roughness 0.005
    reflection { 0.2, 1.0 fresnel on }
    conserve_energy
}
// F_Glass9 and F_Glass10 vary the reflection with the angle by falloff 1 instead of Fresnel.
#declare F_Glass9 = finish {
    ambient 0 diffuse 0
    specular 0.8 roughness 0.001
    reflection { 0.05, 1.0 }
    conserve_energy
}
#declare F_Glass10 = finish {
    ambient 0 diffuse 0.1
    specular 0.6 roughness 0.002
    reflection { 0.05, 1.0 }
    conserve_energy
}

// ---- Interiors (see "Differs from POV-Ray" at the top) ------------------------------
#declare I_Glass1 = interior { ior 1.5 }   // POV-Ray: fade_distance 1.0 fade_power 2
#declare I_Glass2 = interior { ior 1.5 }   // POV-Ray: fade_distance 0.5 fade_power 1001
#declare I_Glass3 = interior { ior 1.5 }   // POV-Ray: fade_distance 1.0 fade_power 1001
#declare I_Glass4 = interior { ior 1.5 }   // POV-Ray: fade_distance 2.0 fade_power 1001

#declare I_Glass_Fade_Sqr1 = interior { I_Glass1 }
#declare I_Glass_Fade_Exp1 = interior { I_Glass2 }
#declare I_Glass_Fade_Exp2 = interior { I_Glass3 }
#declare I_Glass_Fade_Exp3 = interior { I_Glass4 }

#end // Glass_Inc_Temp
