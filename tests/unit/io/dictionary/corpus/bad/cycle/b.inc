fromB 1;
#include "a.inc"
