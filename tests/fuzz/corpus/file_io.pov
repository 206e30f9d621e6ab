// File I/O: write, append, read back, end of file, wrong types.
#fopen F "data.txt" write
#write (F, "a string", 1.5, <1, 2, 3>, "\n")
#write (F, 2, ",", 3, "\n")
#fclose F
#fopen G "data.txt" append
#write (G, "\"quoted\",", 4, "\n")
#fclose G
#fopen R "data.txt" read
#while (defined(R))
  #read (R, A)
  #debug concat(str(0, 0, 0), "\n")
#end
#fopen M "missing.txt" read
#fopen W "/etc/refused.txt" write
