// ct_walkcoach.h: a walking pose source (the Boulic model, the gait-data coach, ...) turned
// into a COACH of a walker model (ct_coach.h): pose at time t -> qpos, with the pelvis height
// calibrated on the nominal body so that its stance feet meet the floor.
#ifndef CT_WALKCOACH_H
#define CT_WALKCOACH_H

#include "ct/kin/ct_coach.h"
#include "ct/motion/ct_gait_pose.h"
#include "ct/walk/ct_walker.h"

// A pose source: the pose at time t (s).
typedef ct_status (*ct_pose_fn)(const void* src, double t, ct_gait_pose* pose);

typedef struct ct_walkcoach_ {
  ct_coach coach;        // the interface (coach.ctx points to this struct)
  ct_pose_fn pose;       // the source
  const void* src;       // its state (owned by the caller)
  ct_walker_map map;     // layout of the driven model
  double pelvis_z;       // m, height added to the pose's vertical oscillation
} ct_walkcoach;

// Wrap a pose source as the coach of model m (which must have the walker's names).
ct_status ct_walkcoach_init(ct_walkcoach* wc, const mjModel* m, ct_pose_fn pose, const void* src,
                            double pelvis_z, const char* name, char* err, int err_sz);

// Pelvis height that puts the lowest of the eight foot points of model m (the nominal body)
// exactly on z = floor_z at the lowest instant of one cycle of the source, sampled at nsamples
// times over [0, period) (with the pelvis at 0, floor_z minus the lowest point's height).
// CT_ERR_ARG for period <= 0 or nsamples < 2, CT_ERR_MODEL for a model without the walker's
// names, or the source's own status ("coach calibration: ..." in err).
ct_status ct_walkcoach_calibrate(const mjModel* m, ct_pose_fn pose, const void* src,
                                 double period, int nsamples, double floor_z, double* pelvis_z,
                                 char* err, int err_sz);

// Pelvis height that puts the feet on z = floor_z where they stand: at each of the n instants
// t[i] (s) the lowest of the four points of foot side[i] (0 right, 1 left) with the pelvis at
// 0, and the pelvis so that the median of those heights is floor_z. For a source whose stance
// instants are known (a clip's flat-foot frames, ct_bvhcoach_flat_frames), where the lowest
// instant of ct_walkcoach_calibrate is one frame of noise or a foot dipped below the others:
// the stance feet then meet the floor on the median stance frame. CT_ERR_ARG for n < 1.
ct_status ct_walkcoach_calibrate_stance(const mjModel* m, ct_pose_fn pose, const void* src,
                                        const double* t, const int* side, int n, double floor_z,
                                        double* pelvis_z, char* err, int err_sz);

#endif
