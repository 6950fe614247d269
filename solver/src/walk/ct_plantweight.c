// ct_plantweight.c: a built plan read at time t: the weight of each foot's plant and of its
// flat interval, and the ground's height under a point (ct_plant.h, docs/contact.md). The
// plan's building: ct_plant.c and ct_plantroot.c, which call these and are called by none.
#include <math.h>

#include "ct/math/ct_transition.h"
#include "ct/walk/ct_plant.h"
#include "ct_plant_int.h"

double ct_plant_ground_at(const ct_plant_def* d, double x, double y) {
  return d->ground ? d->ground(d->ground_ctx, x, y) : d->floor_z;
}

// the ramped weight of t on the disjoint, ordered intervals [on_k, off_k] (ct_plant.h)
static double interval_weight(const double* on, const double* off, int n, double ramp,
                              double duration, double t) {
  int lo = 0, hi = n;
  double a, b, w = 1.0;
  // the first interval that ends at or after t: a binary search, since this is called at
  // every internal step of the run
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    if (off[mid] < t)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo >= n || t < on[lo]) return 0.0;
  a = on[lo];
  b = off[lo];
  if (ramp > 0 && a > 0) w *= ctu_transition_f(1.0, fmin(1.0, (t - a) / ramp));
  if (ramp > 0 && b < duration) w *= ctu_transition_f(1.0, fmin(1.0, (b - t) / ramp));
  return w;
}

double ct_plant_flat_weight(const ct_plant_plan* p, int side, double t) {
  if (!p || side < 0 || side > 1) return 0.0;
  return interval_weight(p->flat_a[side], p->flat_b[side], p->nflat[side], p->def.ramp,
                         p->duration, t);
}

double ct_plant_weight(const ct_plant_plan* p, int side, double t) {
  if (!p || side < 0 || side > 1) return 0.0;
  return interval_weight(p->on[side], p->off[side], p->n[side], p->def.ramp, p->duration, t);
}
