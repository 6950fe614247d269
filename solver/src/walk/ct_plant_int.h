// ct_plant_int.h: private to ct_plant.c and ct_plantroot.c (planted feet and the root that
// follows, ct_plant.h): the coach's samples the plan is read from.
#ifndef CT_PLANT_INT_H
#define CT_PLANT_INT_H

#include "ct/walk/ct_plant.h"

// per foot and sample: the lowest point's height, horizontal speed and position, the window's
// extremes, the sole's pitch, the hip and the four points
typedef struct {
  int n;
  double* z[2];
  double* v[2];
  double* x[2];
  double* y[2];
  double* zmin[2];
  double* zmax[2];
  double* vmin[2];
  double* vmax[2];
  double* pitch[2];   // deg, the sole's pitch: heel to foot_base against the horizontal
  double* hip[2];     // (3 n) m, the hip (the thigh body's origin)
  double* site[2];    // (12 n) m, the four points
  int* lo[2];         // (n) the lowest of them
  double* scratch;    // (window) the percentile's sort
} samples;

// The ground under (x, y): def->ground, or the flat floor at floor_z.
double ct_plant_ground_at(const ct_plant_def* d, double x, double y);

// The root offset on the plan's grid (ct_plant.h: min over the planted feet, the reach bound,
// the clearance bound, the moving average, the clamp) into p->offset, with its range.
void ct_plant_root_offset(ct_plant_plan* p, const samples* s);

// The swing clearance on the plan's grid into p->clear (ct_plant_clearance).
void ct_plant_clearance_grid(ct_plant_plan* p, const samples* s);

#endif
