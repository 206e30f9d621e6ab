#delcare X = 1;
#fopen F "x" write
#write (F, "a")
#frobnicate
# declare Y = 2;
