// ct_coach.h: a COACH source, the predefined motion sampled at any continuous time into the
// configuration qpos of a model. A walking model, a gait-data coach, a BVH clip retargeted on
// a structure, or a blend of coaches are all one of these; the correction never needs to know
// which.
#ifndef CT_COACH_H
#define CT_COACH_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_status.h"

typedef struct ct_coach_ ct_coach;

// Write the coach configuration at time t (s, t >= 0) into qpos (m->nq).
typedef ct_status (*ct_coach_sample_fn)(const ct_coach* coach, double t, mjtNum* qpos);

struct ct_coach_ {
  const char* name;          // "boulic", "gait-data", ...
  const mjModel* model;      // the structure it drives
  ct_coach_sample_fn sample; // evaluation at any t (the time step varies)
  const void* ctx;           // source-specific state, owned by the caller
  double duration;           // s; INFINITY for a periodic source
};

// Sample a coach (checks the arguments).
ct_status ct_coach_sample(const ct_coach* coach, double t, mjtNum* qpos);

#endif
