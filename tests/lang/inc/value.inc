// The value of a #declare that includes this file (makegrass.inc does this).
42 + 0.5
