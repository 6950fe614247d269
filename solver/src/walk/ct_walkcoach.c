#include "ct/walk/ct_walkcoach.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ct/kin/ct_kin.h"
#include "ct/math/ct_sort.h"

static ct_status walkcoach_sample(const ct_coach* coach, double t, mjtNum* qpos) {
  const ct_walkcoach* wc = (const ct_walkcoach*)coach->ctx;
  ct_gait_pose pose;
  ct_status s = wc->pose(wc->src, t, &pose);
  if (s != CT_OK) return s;
  ct_walker_pose_qpos(&wc->map, coach->model, &pose, wc->pelvis_z, qpos);
  return CT_OK;
}

ct_status ct_walkcoach_init(ct_walkcoach* wc, const mjModel* m, ct_pose_fn pose, const void* src,
                            double pelvis_z, const char* name, char* err, int err_sz) {
  ct_status s;
  if (!wc || !m || !pose) return CT_ERR_ARG;
  if ((s = ct_walker_map_init(&wc->map, m, err, err_sz)) != CT_OK) return s;
  wc->pose = pose;
  wc->src = src;
  wc->pelvis_z = pelvis_z;
  wc->coach.name = name;
  wc->coach.model = m;
  wc->coach.sample = walkcoach_sample;
  wc->coach.ctx = wc;
  wc->coach.duration = INFINITY;
  return CT_OK;
}

// the lowest of the four points of foot side (0 right, 1 left; -1 both) of the pose at t, with
// the pelvis at z = 0 (the feet far below the floor), into *z
static ct_status lowest_at(const mjModel* m, mjData* d, const ct_walker_map* map, ct_pose_fn pose,
                           const void* src, double t, int side, double* z) {
  ct_gait_pose p;
  ct_status s = pose(src, t, &p);
  if (s != CT_OK) return s;
  ct_walker_pose_qpos(map, m, &p, 0.0, d->qpos);
  mj_kinematics(m, d);
  *z = INFINITY;
  for (int sd = 0; sd < 2; sd++) {
    if (side >= 0 && side != sd) continue;
    for (int k = 0; k < 4; k++) *z = fmin(*z, d->site_xpos[3 * map->site[sd][k] + 2]);
  }
  return CT_OK;
}

static ct_status pose_failed(ct_status s, char* err, int err_sz) {
  snprintf(err, (size_t)err_sz, "coach calibration: the pose source failed (%s)", ct_strerror(s));
  return s;
}

ct_status ct_walkcoach_calibrate(const mjModel* m, ct_pose_fn pose, const void* src,
                                 double period, int nsamples, double floor_z, double* pelvis_z,
                                 char* err, int err_sz) {
  ct_walker_map map;
  mjData* d;
  double lowest = INFINITY, z;
  ct_status s;
  if (!(period > 0) || nsamples < 2) return CT_ERR_ARG;
  if ((s = ct_walker_map_init(&map, m, err, err_sz)) != CT_OK) return s;
  if (!(d = mj_makeData(m))) return CT_ERR_NOMEM;
  // lowest foot point over one cycle
  for (int i = 0; i < nsamples && s == CT_OK; i++)
    if ((s = lowest_at(m, d, &map, pose, src, period * i / nsamples, -1, &z)) == CT_OK)
      lowest = fmin(lowest, z);
  mj_deleteData(d);
  if (s != CT_OK) return pose_failed(s, err, err_sz);
  *pelvis_z = floor_z - lowest;
  return CT_OK;
}

ct_status ct_walkcoach_calibrate_stance(const mjModel* m, ct_pose_fn pose, const void* src,
                                        const double* t, const int* side, int n, double floor_z,
                                        double* pelvis_z, char* err, int err_sz) {
  ct_walker_map map;
  mjData* d;
  double* low;
  ct_status s;
  if (n < 1 || !t || !side) return CT_ERR_ARG;
  if ((s = ct_walker_map_init(&map, m, err, err_sz)) != CT_OK) return s;
  if (!(d = mj_makeData(m))) return CT_ERR_NOMEM;
  if (!(low = (double*)malloc(sizeof(double) * (size_t)n))) {
    mj_deleteData(d);
    return CT_ERR_NOMEM;
  }
  for (int i = 0; i < n && s == CT_OK; i++)
    s = lowest_at(m, d, &map, pose, src, t[i], side[i] ? 1 : 0, &low[i]);
  mj_deleteData(d);
  if (s != CT_OK) {
    free(low);
    return pose_failed(s, err, err_sz);
  }
  ctu_sort(low, n);
  *pelvis_z = floor_z - (n % 2 ? low[n / 2] : 0.5 * (low[n / 2 - 1] + low[n / 2]));
  free(low);
  return CT_OK;
}
