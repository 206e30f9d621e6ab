#declare Ball = sphere { <0, 1, 0>, 0.5 }
#local Hidden = 42;
#declare Visible = 7;
