#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} };
#declare A[1][2] = 7;
#ifdef (A[0][1]) #debug str(A[1][2], 0, 1) #end
color_map { [0 rgb 1] [0.5 color Red] [1 rgb <0,0,1>] }
#declare F = function(x, y) { x * x + y }
