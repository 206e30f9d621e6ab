#declare C1 = color red 1 green 0.5 blue 0.25 filter 0.1 transmit 0.2;
#declare C2 = colour Red filter 0.5;
#declare C3 = rgbft <1, 1, 1, 0.5, 0.5>;
#declare C4 = rgb 1 + 2 rgbt <0,0,0,1>;
pigment { checker color C1 color C2 }
#declare V = C3.red + C3.filter * C3.transmit;
