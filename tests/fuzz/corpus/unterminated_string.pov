#declare S = "never closed
sphere { 0, 1 }
