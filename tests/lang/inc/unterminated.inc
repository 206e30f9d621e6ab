#if (1)
  #declare Never_Closed = 1;
