// Token-level directives: branches that split blocks and expressions, macros that expand to
// fragments, #include as a value, untaken branches with junk in them.
#declare Merge = 1;
#if (Merge) merge { #else union { #end
  sphere { 0, 1 } box { -1, 1 }
}
#declare V = 1 + (#if (Merge) 10 #else 20 #end) * 2;
#macro Sum(P, Q) P + Q #end
#declare S = Sum(1, 2) * 3;
#macro Open() < #end
#declare W = Open() 1, 2, 3>;
#macro Opt(A, optional B) #ifdef (B) A + B #else A #end #end
#declare O = Opt(1) + Opt(1, 2);
#if (0) this is } never { parsed #end
#switch (2) #case (1) ] ] ] #break #case (2) #declare C = 2; #break #end
#declare Arr = array[2][2] { {1 2} {3, 4,} }
#ifdef (Arr[1][1]) #debug concat(str(dimension_size(Arr, 2), 0, 0), vstr(3, <1,2,3>, ",", 0, 1), "\n") #end
#declare deprecated once "old" D = 1;
#declare E = D + 1;
#version 3.7;
#while (C > 0) #declare C = C - 1; #if (C = 0) #break #end #end
