#include "cycle_b.inc"
