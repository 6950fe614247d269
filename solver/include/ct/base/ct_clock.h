// ct_clock.h: the one clock and the one pi of the project (base layer: no MuJoCo).
#ifndef CT_CLOCK_H
#define CT_CLOCK_H

// pi, to the double's precision (the same value as MuJoCo's mjPI, for the layers below MuJoCo)
#define CT_PI 3.14159265358979323846

// Seconds on the monotonic clock (CLOCK_MONOTONIC): for durations within one process only.
double ct_clock_s(void);

#endif
