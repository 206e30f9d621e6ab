#macro Flake(C, R, Depth)
  sphere { C, R }
  #if (Depth > 0)
    #local I = 0;
    #while (I < 9)
      Flake(C + vrotate(<R * 1.5, 0, 0>, <0, I * 40, 0>), R / 3, Depth - 1)
      #local I = I + 1;
    #end
  #end
#end
union { Flake(<0,0,0>, 1, 2) }
