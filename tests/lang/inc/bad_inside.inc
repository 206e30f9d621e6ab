#declare Fine = 1;
#declare Broken = Fine + ;
