difference {
  box { <-1,-1,-1>, <1,1,1> }
  cylinder { -2*x, 2*x, 0.5 }
  union { sphere { 0, 1.2 inverse } torus { 1, 0.2 rotate 90*x } }
  intersection { cone { 0, 1, y, 0 open } plane { -y, 0 } }
  translate <0, 1, 0> rotate <0, 30, 0> scale 2 no_shadow
}
