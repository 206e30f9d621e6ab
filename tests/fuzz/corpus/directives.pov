#declare A = 1;
#local B = A * 2 + -3 / 4;
#undef B
#ifdef (A) #debug "A\n" #else #warning "no A" #end
#ifndef (Q) #declare Q = <1, 2, 3>.x; #end
#for (I, 0, 10, 2) #declare A = A + I; #end
#switch (A)
  #case (1) #debug "one" #break
  #range (2, 5) #debug "few"
  #else #error concat("many: ", str(A, 0, 0))
#end
#if (A = 1 & B != 2 | !(A >= 3)) #elseif (A <= 0) #else #end
