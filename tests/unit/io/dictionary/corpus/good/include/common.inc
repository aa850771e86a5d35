FoamFile
{
    version 2.0;
    object  common;
}
sharedValue 42;
#include "more.inc"
