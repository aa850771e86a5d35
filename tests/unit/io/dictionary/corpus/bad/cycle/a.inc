fromA 1;
#include "b.inc"
