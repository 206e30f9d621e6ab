#declare F = function(x, y) { x * x + y }
#default { finish { ambient 0.1 } }
#ifdef (A[1]) #end
union { #if (1) sphere { 0 1 } }
#end ) ] #else
