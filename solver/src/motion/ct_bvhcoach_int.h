// ct_bvhcoach_int.h: the parts of the BVH coach (ct_bvhcoach.h) shared by its files: the
// calibration of the anatomical frames on the clip's own frames (ct_bvhcalib.c), and the
// small frame helper both use.
#ifndef CT_BVHCOACH_INT_H
#define CT_BVHCOACH_INT_H

#include "ct/motion/ct_bvhcoach.h"

// thresholds of the calibration (docs/coach-bvh.md, "Anatomical frames")
#define CT_BVHCALIB_STILL 0.15     // leg lengths per s: a foot slower than this is still
#define CT_BVHCALIB_WINDOW 0.025   // s: half the window of the foot's speed (central difference)
#define CT_BVHCALIB_PITCH 5.0      // deg: a still foot within this of the still frames' median
                                   // pitch is flat (a foot held on its toes is not)
#define CT_BVHCALIB_SLOWEST 0.05   // share of frames taken, slowest first, when no foot is still
#define CT_BVHCALIB_KNEE 20.0      // deg: a knee flexed more than this gives the knee's axis

// The frame whose columns are x, y = z cross x, z (x made orthogonal to z first); 0 when z is
// zero or x along it.
int ct_bvhcoach_frame_from(double out[9], const double x[3], const double z[3]);

// The anatomical frames C_* of bc (its skeleton, world, t0 and scale set) from the clip's
// frames after t0: docs/coach-bvh.md. CT_ERR_NOMEM, or CT_ERR_MODEL naming the segment whose
// frame is degenerate.
ct_status ct_bvhcoach_calibrate(ct_bvhcoach* bc, char* err, int err_sz);

// The ground under the clip (ct_bvhcalib.c): a plane fitted by least squares to the ankle and
// toe joints (or the foot's tip) of every flat-foot frame of both sides, with one height per
// side and joint and one tilt, along the points' widest horizontal direction (the walk's; across
// it they spread too little to tell a tilt from a roll); bc->up becomes its normal and
// bc->ground_tilt_deg its angle from the file's up axis. 0 (bc unchanged) when there are fewer
// than 20 such frames, when they cover less than a leg's length along that direction, or when
// the plane is steeper than CT_BVHCOACH_GROUND_MAX_DEG; else 1.
int ct_bvhcoach_fit_ground(ct_bvhcoach* bc);

#endif
