// ct_bvhcoach.h: a BVH clip (ct_bvh.h) of any humanoid layout (its skeleton found by
// ct_bvhskel.h) retargeted onto the walker as a walking pose source (ct_pose_fn of
// ct_walkcoach.h): at time t, the pelvis translation and orientation, the angles of both legs
// and those of the upper body (trunk, shoulders, elbows) in the walker's joint conventions
// (ct_gait_pose.h, docs/walker.md); and its inverse, for the export. Files: ct_bvhcoach.c
// (init, pose, inverse), ct_bvhcalib.c (the anatomical frames). The equations and their
// assumptions: docs/coach-bvh.md.
#ifndef CT_BVHCOACH_H
#define CT_BVHCOACH_H

#include "ct/motion/ct_bvh.h"
#include "ct/motion/ct_bvhskel.h"
#include "ct/motion/ct_gait_pose.h"

#define CT_BVHCOACH_START_AUTO (-1.0)  // ct_bvhcoach_def.start: after the reference pose
enum { CT_BVHCOACH_GROUND_AXIS = 0, CT_BVHCOACH_GROUND_FIT = 1 };  // ct_bvhcoach_def.ground
#define CT_BVHCOACH_GROUND_MAX_DEG 10.0  // a fitted plane steeper than this is not a floor

typedef struct ct_bvhcoach_def_ {
  double start;              // s, clip time mapped to t = 0, or CT_BVHCOACH_START_AUTO (the
                             // default): the first frame after a reference pose and the frames
                             // where the body settles from it (ct_bvhskel.h, ref_frames)
  double leg_length;         // m, the walker's thigh + shank (0.491 H); default 0.491 x 1.75
  int own_size;              // 1: the clip at its own size, scale = the metres per unit of the
                             // file's unit (ct_bvhskel_units[skel.unit]), leg_length unused (the
                             // walker is the clip's body, ct_body.h); default 0: leg_length
  ct_bvh_interp interp;      // between frames; default CT_BVH_SLERP
  ct_bvhskel_def skel;       // joints named per role (coach.bvh_map); default all found by shape
  int ground;                // CT_BVHCOACH_GROUND_AXIS: the floor is level in the file (its up
                             // axis); CT_BVHCOACH_GROUND_FIT: the plane fitted to the stance
                             // feet's joints (a capture floor tilted in the file); default AXIS
} ct_bvhcoach_def;

#define CT_BVHCOACH_NANGLE 23  // the pose's angle fields (ct_gait_pose.h), unwrapped one by one

typedef struct ct_bvhcoach_ {
  const ct_bvh* bvh;         // the clip (owned by the caller, must outlive the coach)
  ct_bvhcoach_def def;
  ct_bvhskel skel;           // the roles found (joints, carriers, up axis, reference frames)
  double t0;                 // s, the clip time of t = 0 (def.start, or the automatic start)
  int j_pelvis, j_thigh[2], j_knee[2], j_ankle[2], j_toe[2];  // role joints (j_toe -1: none)
  int c_thigh[2], c_shank[2], c_foot[2];  // the joints whose frames carry thigh, shank, foot
  double bvh_leg;            // file units: hip-to-knee plus knee-to-ankle (ct_bvhskel.leg)
  double scale;              // m per file unit: leg_length / bvh_leg, or the unit's (own_size)
  double heading;            // rad: the clip's mean walking direction about the up axis, in the
                             // file's horizontal plane, rotated onto +x
  double world[9];           // file world -> walker world (row major): rows x forward
                             // (the heading), y left, z up (the file's up axis)
  double origin[3];          // file units: the hip joints' midpoint at t0
  double C_pelvis[9], C_thigh[2][9], C_shank[2][9], C_foot[2][9], C_toe[2][9];
                             // anatomical frame of each segment in its carrier's frame
  double up[3];              // the ground's up (file axes, unit): the file's up axis, or the
                             // normal of the plane fitted to the stance feet (def.ground)
  double ground_tilt_deg;    // its angle from the file's up axis (0: the axis itself)
  double duration;           // s of clip after t0
  int has_upper;             // 1 if the trunk and arms were found (retargeted), else 0
  int j_torso, j_shoulder[2], j_elbow[2], j_wrist[2];  // joint indices (has_upper)
  double C_torso[9];         // the thorax's anatomical frame in the trunk joint's frame
  int n_stance[2];           // frames the foot frames were calibrated on, per side
  int stance_fallback[2];    // 1: no still foot: the foot's slowest frames were used
  int n_knee[2];             // frames the knee axis was calibrated on (0: the pelvis's axis)
  double angle_ref[CT_BVHCOACH_NANGLE];  // rad: the middle of the arc each pose angle covers
                             // over the clip; the pose keeps every angle within pi of it
                             // (continuous: docs/coach-bvh.md, "Angles")
} ct_bvhcoach;

// Default definition (roles found by shape, automatic start, slerp, leg of the 1.75 m walker).
ct_bvhcoach_def ct_default_bvhcoach_def(void);

// Find the skeleton (ct_bvhskel_find), measure the leg, the heading and the anatomical frames
// (calibrated on the clip's own frames: docs/coach-bvh.md). Errors name the file and the role
// (with its candidates), or a start outside the clip.
ct_status ct_bvhcoach_init(ct_bvhcoach* bc, const ct_bvh* bvh, const ct_bvhcoach_def* def,
                           char* err, int err_sz);

// The frames the foot frames of side s (0 right, 1 left) are calibrated on: flat[k] = 1 for
// the clip's frame first + k, first the first frame at or after t0, k < n (n at least the
// frames from first to the end). Returns their count, -1 on bad arguments or no memory.
int ct_bvhcoach_flat_frames(const ct_bvhcoach* bc, int side, unsigned char* flat, int n);

// The walking pose at t (s from start; clamped to [0, duration]).
ct_status ct_bvhcoach_pose(const ct_bvhcoach* bc, double t, ct_gait_pose* pose);

// The same as a ct_pose_fn (src is a const ct_bvhcoach*).
ct_status ct_bvhcoach_pose_fn(const void* src, double t, ct_gait_pose* pose);

// The inverse of the retargeting (docs/export.md): the clip's joints at t (s from start) with
// the segments the retargeting maps (the pelvis's position and orientation, per side the
// thigh, shank, foot and toes) set from a walking pose, and everything else from the clip:
// every other joint's local rotation (the joints between a role and its carrier included),
// and the angles the retargeting drops (the knee's and the toes' off-axis angles, the foot's
// rotation about its sole normal). The rotation set for a segment is its role joint's; a
// pelvis below the root turns the root (and so the whole body, the spine included). offset: the joints'
// OFFSETs to pose with (file units, [njoint][3]; NULL: the clip's own), e.g. the legs scaled
// by a caricature. Out: R the local rotation of every joint (row major, as ct_bvh_local's),
// root the root joint's origin in the file's world (file units). A pose from
// ct_bvhcoach_pose(t) gives back the clip's frames at start + t (to rounding).
ct_status ct_bvhcoach_invert(const ct_bvhcoach* bc, double t, const ct_gait_pose* pose,
                             const double (*offset)[3], double R[][9], double root[3]);

#endif
