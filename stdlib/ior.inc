// snell standard library: ior.inc
//
// snell's own version of POV-Ray 3.7's ior.inc: indices of refraction (iorX) and POV-Ray
// dispersion values (dispX) of glasses and gemstones, with the same identifiers and values
// as POV-Ray's file. Use as `interior { ior iorCrownGlass }`.
//
// snell renders ior but not dispersion; the dispX values are declared anyway (they are plain
// numbers) so scenes that mention them still parse. POV-Ray's `dispersion` is the ratio of
// the ior for violet to the ior for red. From an ior n and a spread d of the ior across the
// spectrum (nG - nB for gems, nh - nC for the Schott glasses) it is about
//     1 + d / (n - d/2)
// which is how each dispX below is written.
//
// Not provided:
//   FnPovDispersion   (a user function; snell has no function { } yet. Its formula is the
//                     expression above, written out in each dispX.)

#ifndef (Ior_Inc_Temp)
#declare Ior_Inc_Temp = 1;

#ifdef (View_POV_Include_Stack)
    #debug "including ior.inc\n"
#end

// ---- Schott glasses, from the ior at the h (404.7 nm), D and C lines: ior = nD, ----------
// spread = nh - nC
#declare iorCrownGlassBaK1    = 1.57241;
#declare dispCrownGlassBaK1   = 1 + (1.58941 - 1.56949) / (1.57241 - (1.58941 - 1.56949) / 2);
#declare iorCrownGlassBK7     = 1.51673;
#declare dispCrownGlassBK7    = 1 + (1.53024 - 1.51432) / (1.51673 - (1.53024 - 1.51432) / 2);
#declare iorFlintGlassF2      = 1.61989;
#declare dispFlintGlassF2     = 1 + (1.65064 - 1.61503) / (1.61989 - (1.65064 - 1.61503) / 2);
#declare iorFlintGlassLaSFN9  = 1.85002;
#declare dispFlintGlassLaSFN9 = 1 + (1.89844 - 1.84256) / (1.85002 - (1.89844 - 1.84256) / 2);
#declare iorFlintGlassSF11    = 1.78446;
#declare dispFlintGlassSF11   = 1 + (1.84208 - 1.77599) / (1.78446 - (1.84208 - 1.77599) / 2);

// Common names for those glasses.
#declare iorCrownGlass   = iorCrownGlassBK7;   #declare dispCrownGlass  = dispCrownGlassBK7;
#declare iorFlintGlass   = iorFlintGlassSF11;  #declare dispFlintGlass  = dispFlintGlassSF11;
#declare iorWindowGlass  = iorCrownGlassBK7;   #declare dispWindowGlass = dispCrownGlassBK7;
#declare iorGlass        = iorWindowGlass;     #declare dispGlass       = dispWindowGlass;

// ---- Gemstones, from ior and spread (nG - nB) ----------------------------------------
#declare iorAlmandineGarnet     = 1.790;
#declare dispAlmandineGarnet    = 1 + 0.024 / (1.790 - 0.024 / 2);
#declare iorAndalusite          = 1.64;
#declare dispAndalusite         = 1 + 0.016 / (1.64 - 0.016 / 2);
#declare iorAndraditeGarnet     = 1.888;
#declare dispAndraditeGarnet    = 1 + 0.057 / (1.888 - 0.057 / 2);
#declare iorApatite             = 1.63;
#declare dispApatite            = 1 + 0.013 / (1.63 - 0.013 / 2);
#declare iorBeryl               = 1.58;
#declare dispBeryl              = 1 + 0.014 / (1.58 - 0.014 / 2);
#declare iorChromeDiopside      = 1.69;
#declare dispChromeDiopside     = 1 + 0.019 / (1.69 - 0.019 / 2);
#declare iorChrysoberyl         = 1.746;
#declare dispChrysoberyl        = 1 + 0.015 / (1.746 - 0.015 / 2);
#declare iorCubicZirconia       = 2.16;
#declare dispCubicZirconia      = 1 + 0.060 / (2.16 - 0.060 / 2);   // not zircon
#declare iorCorundum            = 1.766;
#declare dispCorundum           = 1 + 0.018 / (1.766 - 0.018 / 2);
#declare iorDemantoidGarnet     = 1.885;
#declare dispDemantoidGarnet    = 1 + 0.057 / (1.885 - 0.057 / 2);
#declare iorDiamond             = 2.417;
#declare dispDiamond            = 1 + 0.044 / (2.417 - 0.044 / 2);
#declare iorFluorite            = 1.434;
#declare dispFluorite           = 1 + 0.007 / (1.434 - 0.007 / 2);
#declare iorGrossulariteGarnet  = 1.740;
#declare dispGrossulariteGarnet = 1 + 0.028 / (1.740 - 0.028 / 2);
#declare iorIolite              = 1.55;
#declare dispIolite             = 1 + 0.017 / (1.55 - 0.017 / 2);
#declare iorKyanite             = 1.73;
#declare dispKyanite            = 1 + 0.020 / (1.73 - 0.020 / 2);
#declare iorPeridot             = 1.654;
#declare dispPeridot            = 1 + 0.020 / (1.654 - 0.020 / 2);
#declare iorPyropeGarnet        = 1.74;
#declare dispPyropeGarnet       = 1 + 0.022 / (1.74 - 0.022 / 2);
#declare iorQuartz              = 1.544;
#declare dispQuartz             = 1 + 0.013 / (1.544 - 0.013 / 2);
#declare iorRhodoliteGarnet     = 1.76;
#declare dispRhodoliteGarnet    = 1 + 0.026 / (1.76 - 0.026 / 2);
#declare iorSpessartiteGarnet   = 1.81;
#declare dispSpessartiteGarnet  = 1 + 0.027 / (1.81 - 0.027 / 2);
#declare iorSphene              = 1.70;
#declare dispSphene             = 1 + 0.051 / (1.70 - 0.051 / 2);
#declare iorSpinel              = 1.712;
#declare dispSpinel             = 1 + 0.020 / (1.712 - 0.020 / 2);
#declare iorTopaz               = 1.620;
#declare dispTopaz              = 1 + 0.014 / (1.620 - 0.014 / 2);
#declare iorTourmaline          = 1.624;
#declare dispTourmaline         = 1 + 0.017 / (1.624 - 0.017 / 2);
#declare iorTsavoriteGarnet     = 1.740;
#declare dispTsavoriteGarnet    = 1 + 0.028 / (1.740 - 0.028 / 2);
#declare iorSpodumene           = 1.67;
#declare dispSpodumene          = 1 + 0.017 / (1.67 - 0.017 / 2);
#declare iorZircon              = 1.95;
#declare dispZircon             = 1 + 0.039 / (1.95 - 0.039 / 2);   // not cubic zirconia
#declare iorZoisite             = 1.70;
#declare dispZoisite            = 1 + 0.030 / (1.70 - 0.030 / 2);

// ---- Other names of the same minerals ---------------------------------------------------
#declare iorAgate              = iorQuartz;
#declare dispAgate             = dispQuartz;
#declare iorAlexandrite        = iorChrysoberyl;
#declare dispAlexandrite       = dispChrysoberyl;
#declare iorAmethyst           = iorQuartz;
#declare dispAmethyst          = dispQuartz;
#declare iorAmetrine           = iorQuartz;
#declare dispAmetrine          = dispQuartz;
#declare iorAquamarine         = iorBeryl;
#declare dispAquamarine        = dispBeryl;
#declare iorAventurine         = iorQuartz;
#declare dispAventurine        = dispQuartz;
#declare iorChalcedony         = iorQuartz;
#declare dispChalcedony        = dispQuartz;
#declare iorCitrine            = iorQuartz;
#declare dispCitrine           = dispQuartz;
#declare iorEmerald            = iorBeryl;
#declare dispEmerald           = dispBeryl;
#declare iorHiddenite          = iorSpodumene;
#declare dispHiddenite         = dispSpodumene;
#declare iorKunzite            = iorSpodumene;
#declare dispKunzite           = dispSpodumene;
#declare iorMorganite          = iorBeryl;
#declare dispMorganite         = dispBeryl;
#declare iorOnyx               = iorQuartz;
#declare dispOnyx              = dispQuartz;
#declare iorPadparadscha       = iorCorundum;
#declare dispPadparadscha      = dispCorundum;
#declare iorRoseQuartz         = iorQuartz;
#declare dispRoseQuartz        = dispQuartz;
#declare iorRuby               = iorCorundum;
#declare dispRuby              = dispCorundum;
#declare iorSapphire           = iorCorundum;
#declare dispSapphire          = dispCorundum;
#declare iorSmokyQuartz        = iorQuartz;
#declare dispSmokyQuartz       = dispQuartz;
#declare iorTanzanite          = iorZoisite;
#declare dispTanzanite         = dispZoisite;
#declare iorTigersEye          = iorQuartz;
#declare dispTigersEye         = dispQuartz;
#declare iorCyanite            = iorKyanite;
#declare dispCyanite           = dispKyanite;
#declare iorCZ                 = iorCubicZirconia;
#declare dispCZ                = dispCubicZirconia;
#declare iorDisthene           = iorKyanite;
#declare dispDisthene          = dispKyanite;
#declare iorGarnetAlmandine    = iorAlmandineGarnet;
#declare dispGarnetAlmandine   = dispAlmandineGarnet;
#declare iorGarnetAndradite    = iorAndraditeGarnet;
#declare dispGarnetAndradite   = dispAndraditeGarnet;
#declare iorGarnetDemantoid    = iorDemantoidGarnet;
#declare dispGarnetDemantoid   = dispDemantoidGarnet;
#declare iorGarnetGrossularite = iorGrossulariteGarnet;
#declare dispGarnetGrossularite = dispGrossulariteGarnet;
#declare iorGarnetPyrope       = iorPyropeGarnet;
#declare dispGarnetPyrope      = dispPyropeGarnet;
#declare iorGarnetRhodolite    = iorRhodoliteGarnet;
#declare dispGarnetRhodolite   = dispRhodoliteGarnet;
#declare iorGarnetSpessartite  = iorSpessartiteGarnet;
#declare dispGarnetSpessartite = dispSpessartiteGarnet;
#declare iorGarnetTsavorite    = iorTsavoriteGarnet;
#declare dispGarnetTsavorite   = dispTsavoriteGarnet;
#declare iorMunkrudite         = iorKyanite;
#declare dispMunkrudite        = dispKyanite;
#declare iorZirconia           = iorCubicZirconia;
#declare dispZirconia          = dispCubicZirconia;

// ---- Materials with an ior only ---------------------------------------------------------
#declare iorAdulariaMoonstone  = 1.52;
#declare iorAmazonite          = 1.53;
#declare iorAmber              = 1.54;
#declare iorAndesine           = 1.53;
#declare iorCoral              = 1.486;
#declare iorIvory              = 1.540;
#declare iorJadeite            = 1.67;  // "hard jade"
#declare iorJasper             = 1.54;
#declare iorLabradorite        = 1.56;
#declare iorLapisLazuli        = 1.5;  // lazurite compound; other sources give 1.610
#declare iorMalachite          = 1.655;
#declare iorMoissanite         = 2.670;  // silicon carbide
#declare iorNephriteJade       = 1.62;  // "soft jade"
#declare iorOpal               = 1.45;
#declare iorOrthoclase         = 1.52;
#declare iorPearl              = 1.53;
#declare iorPrehnite           = 1.64;
#declare iorTurquoise          = 1.610;

#declare iorJadeNephrite      = iorNephriteJade;
#declare iorFireOpal          = iorOpal;
#declare iorMoonstoneAdularia = iorAdulariaMoonstone;
#declare iorMossOpal          = iorOpal;

#end // Ior_Inc_Temp
