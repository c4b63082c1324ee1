/* trig.c - the fallback of hn_sincos beyond its reduction's range (see trig.h). */
#include "numerics/trig.h"

void hn_sincos_libm(double x, double *s, double *c)
{
    *s = sin(x);
    *c = cos(x);
}
