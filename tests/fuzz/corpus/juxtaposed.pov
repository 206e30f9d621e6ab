sphere { <0,0,0> 1 } box { <0,0,0> <1,1,1> } cylinder { 0 y 1 }
#declare X = <0,0,0> -1;
translate < -1 0 0 > rotate x*90 scale (1 < 2)
