// snell standard library: golds.inc
//
// snell's own version of POV-Ray's golds.inc: five gold pigments (P_Gold1..5, from reddish to
// pale), five gold finishes (F_MetalA..E, from soft to hard) and the 25 textures combining
// them, T_Gold_1A .. T_Gold_5E (also named T01..T25), with the same identifiers and values as
// POV-Ray 3.7. The finish values are derived from the pigments exactly as POV-Ray derives
// them, so the helper identifiers (GoldBase, CVect1..5, R_Gold*, A_Gold*, D_Gold*, M) are
// declared too, as in POV-Ray.
//
// Note: metals.inc includes this file and then redeclares F_MetalA..E with its own (non-gold)
// values; the T_Gold_* textures keep the gold finishes, as in POV-Ray.
//
// Not provided: nothing; everything in POV-Ray's file is here.

#ifndef (Gold_Inc_Temp)
#declare Gold_Inc_Temp = 1;

#ifdef (View_POV_Include_Stack)
    #debug "including golds.inc\n"
#end

// ---- Pigments: row 1 is the reddest gold, row 5 the palest -------------------------------
#declare GoldBase = <1.00, 0.875, 0.575>;
#declare CVect1 = GoldBase - <0.00, 0.20, 0.40>;
#declare CVect2 = GoldBase - <0.00, 0.15, 0.30>;
#declare CVect3 = GoldBase - <0.00, 0.10, 0.20>;
#declare CVect4 = GoldBase - <0.00, 0.05, 0.10>;
#declare CVect5 = GoldBase;

#declare P_Gold1 = rgb CVect1;
#declare P_Gold2 = rgb CVect2;
#declare P_Gold3 = rgb CVect3;
#declare P_Gold4 = rgb CVect4;
#declare P_Gold5 = rgb CVect5;

// ---- Finish ingredients: column A is the softest, column E the hardest ----------------
// Reflection colour R and ambient colour A are tinted by the pigment; the diffuse share D is
// what is left of 1 after the mean reflection and ambient, never negative.
#declare R_GoldA = P_Gold1 * 0.30 + <0.25, 0.25, 0.25>;
#declare R_GoldB = P_Gold2 * 0.35 + <0.25, 0.25, 0.25>;
#declare R_GoldC = P_Gold3 * 0.40 + <0.25, 0.25, 0.25>;
#declare R_GoldD = P_Gold4 * 0.45 + <0.25, 0.25, 0.25>;
#declare R_GoldE = P_Gold5 * 0.50 + <0.25, 0.25, 0.25>;

#declare A_GoldA = P_Gold1 * 0.12 + <0.1, 0.1, 0.1>;
#declare A_GoldB = P_Gold2 * 0.10 + <0.1, 0.1, 0.1>;
#declare A_GoldC = P_Gold3 * 0.08 + <0.1, 0.1, 0.1>;
#declare A_GoldD = P_Gold4 * 0.05 + <0.1, 0.1, 0.1>;
#declare A_GoldE = P_Gold5 * 0.02 + <0.1, 0.1, 0.1>;

#declare D_GoldA = max(0, 1 - ((R_GoldA.red + R_GoldA.green + R_GoldA.blue) / 3
                            + (A_GoldA.red + A_GoldA.green + A_GoldA.blue) / 3));
#declare D_GoldB = max(0, 1 - ((R_GoldB.red + R_GoldB.green + R_GoldB.blue) / 3
                            + (A_GoldB.red + A_GoldB.green + A_GoldB.blue) / 3));
#declare D_GoldC = max(0, 1 - ((R_GoldC.red + R_GoldC.green + R_GoldC.blue) / 3
                            + (A_GoldC.red + A_GoldC.green + A_GoldC.blue) / 3));
#declare D_GoldD = max(0, 1 - ((R_GoldD.red + R_GoldD.green + R_GoldD.blue) / 3
                            + (A_GoldD.red + A_GoldD.green + A_GoldD.blue) / 3));
#declare D_GoldE = max(0, 1 - ((R_GoldE.red + R_GoldE.green + R_GoldE.blue) / 3
                            + (A_GoldE.red + A_GoldE.green + A_GoldE.blue) / 3));

#declare M = 1;   // metallic amount of the gold finishes

// ---- Finishes ---------------------------------------------------------------------------
#declare F_MetalA = finish {
    ambient A_GoldA diffuse D_GoldA brilliance 2
    specular 0.20 roughness 1/20
    metallic M
    reflection R_GoldA
}
#declare F_MetalB = finish {
    ambient A_GoldB diffuse D_GoldB brilliance 3
    specular 0.30 roughness 1/60
    metallic M
    reflection R_GoldB
}
#declare F_MetalC = finish {
    ambient A_GoldC diffuse D_GoldC brilliance 4
    specular 0.60 roughness 1/80
    metallic M
    reflection R_GoldC
}
#declare F_MetalD = finish {
    ambient A_GoldD diffuse D_GoldD brilliance 5
    specular 0.70 roughness 1/100
    metallic M
    reflection R_GoldD
}
#declare F_MetalE = finish {
    ambient A_GoldE diffuse D_GoldE brilliance 6
    specular 0.80 roughness 1/120
    metallic M
    reflection R_GoldE
}

// ---- Textures: T_Gold_<pigment row><finish column> ------------------------------------
#declare T_Gold_1A = texture { pigment { P_Gold1 } finish { F_MetalA } }
#declare T_Gold_1B = texture { pigment { P_Gold1 } finish { F_MetalB } }
#declare T_Gold_1C = texture { pigment { P_Gold1 } finish { F_MetalC } }
#declare T_Gold_1D = texture { pigment { P_Gold1 } finish { F_MetalD } }
#declare T_Gold_1E = texture { pigment { P_Gold1 } finish { F_MetalE } }

#declare T_Gold_2A = texture { pigment { P_Gold2 } finish { F_MetalA } }
#declare T_Gold_2B = texture { pigment { P_Gold2 } finish { F_MetalB } }
#declare T_Gold_2C = texture { pigment { P_Gold2 } finish { F_MetalC } }
#declare T_Gold_2D = texture { pigment { P_Gold2 } finish { F_MetalD } }
#declare T_Gold_2E = texture { pigment { P_Gold2 } finish { F_MetalE } }

#declare T_Gold_3A = texture { pigment { P_Gold3 } finish { F_MetalA } }
#declare T_Gold_3B = texture { pigment { P_Gold3 } finish { F_MetalB } }
#declare T_Gold_3C = texture { pigment { P_Gold3 } finish { F_MetalC } }
#declare T_Gold_3D = texture { pigment { P_Gold3 } finish { F_MetalD } }
#declare T_Gold_3E = texture { pigment { P_Gold3 } finish { F_MetalE } }

#declare T_Gold_4A = texture { pigment { P_Gold4 } finish { F_MetalA } }
#declare T_Gold_4B = texture { pigment { P_Gold4 } finish { F_MetalB } }
#declare T_Gold_4C = texture { pigment { P_Gold4 } finish { F_MetalC } }
#declare T_Gold_4D = texture { pigment { P_Gold4 } finish { F_MetalD } }
#declare T_Gold_4E = texture { pigment { P_Gold4 } finish { F_MetalE } }

#declare T_Gold_5A = texture { pigment { P_Gold5 } finish { F_MetalA } }
#declare T_Gold_5B = texture { pigment { P_Gold5 } finish { F_MetalB } }
#declare T_Gold_5C = texture { pigment { P_Gold5 } finish { F_MetalC } }
#declare T_Gold_5D = texture { pigment { P_Gold5 } finish { F_MetalD } }
#declare T_Gold_5E = texture { pigment { P_Gold5 } finish { F_MetalE } }

// The same 25 textures by number, T01 = T_Gold_1A ... T25 = T_Gold_5E.
#declare T01 = texture { T_Gold_1A }
#declare T02 = texture { T_Gold_1B }
#declare T03 = texture { T_Gold_1C }
#declare T04 = texture { T_Gold_1D }
#declare T05 = texture { T_Gold_1E }
#declare T06 = texture { T_Gold_2A }
#declare T07 = texture { T_Gold_2B }
#declare T08 = texture { T_Gold_2C }
#declare T09 = texture { T_Gold_2D }
#declare T10 = texture { T_Gold_2E }
#declare T11 = texture { T_Gold_3A }
#declare T12 = texture { T_Gold_3B }
#declare T13 = texture { T_Gold_3C }
#declare T14 = texture { T_Gold_3D }
#declare T15 = texture { T_Gold_3E }
#declare T16 = texture { T_Gold_4A }
#declare T17 = texture { T_Gold_4B }
#declare T18 = texture { T_Gold_4C }
#declare T19 = texture { T_Gold_4D }
#declare T20 = texture { T_Gold_4E }
#declare T21 = texture { T_Gold_5A }
#declare T22 = texture { T_Gold_5B }
#declare T23 = texture { T_Gold_5C }
#declare T24 = texture { T_Gold_5D }
#declare T25 = texture { T_Gold_5E }

#end // Gold_Inc_Temp
