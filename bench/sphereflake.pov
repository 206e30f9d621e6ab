// Sphereflake (after Eric Haines' Standard Procedural Database): a sphere carrying nine
// spheres a third of its size, each carrying nine more, down to Depth levels. Built by a
// recursive macro with vector math per call; every sphere is a child of one union.
// Depth 6 gives 1 + 9 + ... + 9^6 = 597,871 spheres. Parses in POV-Ray 3.7 as well:
//   snell check bench/sphereflake.pov --declare Depth=4
//   povray +Ibench/sphereflake.pov Declare=Depth=4 +W320 +H240
#version 3.7;

#ifndef (Depth) #declare Depth = 6; #end
// Textured=1: every sphere names one declared texture (snell shares it instead of copying).
#ifndef (Textured) #declare Textured = 0; #end
#declare FlakeTexture = texture { pigment { rgb <0.8, 0.75, 0.7> } finish { specular 0.5 } }

global_settings { assumed_gamma 1.0 max_trace_level 5 }

camera {
  location <2.6, 2.0, -3.6>
  look_at <0, 0.15, 0>
  angle 38
}

light_source { <-8, 12, -10>, rgb 1 }
light_source { <6, 9, -4>, rgb 0.4 }

background { rgb <0.1, 0.12, 0.16> }

plane { y, -1
  pigment { checker rgb 0.75, rgb 0.35 scale 0.5 }
  finish { diffuse 0.8 }
}

// Sphere at Centre with radius Radius, growing out along the unit vector Dir, and its
// children down to Level 0. The children sit six around the equator and three higher up,
// each touching its parent.
#macro Flake(Centre, Dir, Radius, Level)
  #if (Textured) sphere { Centre, Radius texture { FlakeTexture } } #else sphere { Centre, Radius } #end
  #if (Level > 0)
    // An orthonormal frame (Side, Front, Dir) around the growth direction.
    #local Helper = (abs(Dir.y) < 0.9 ? y : x);
    #local Side = vnormalize(vcross(Dir, Helper));
    #local Front = vcross(Side, Dir);
    #local Child = Radius / 3;
    #local Reach = Radius + Child;
    #for (I, 0, 8)
      #if (I < 6)
        #local Around = radians(60 * I);
        #local Up = radians(-10);
      #else
        #local Around = radians(120 * (I - 6) + 30);
        #local Up = radians(50);
      #end
      #local D = cos(Up) * (cos(Around) * Side + sin(Around) * Front) + sin(Up) * Dir;
      Flake(Centre + Reach * D, D, Child, Level - 1)
    #end
  #end
#end

union {
  Flake(<0, 0, 0>, y, 0.5, Depth)
  texture {
    pigment { rgb <0.8, 0.75, 0.7> }
    finish { ambient 0.05 diffuse 0.6 specular 0.5 roughness 0.01 reflection 0.3 }
  }
}
