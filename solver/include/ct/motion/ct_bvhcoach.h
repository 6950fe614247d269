// ct_bvhcoach.h: a BVH clip (ct_bvh.h) retargeted onto the walker as a walking pose source
// (ct_pose_fn of ct_walkcoach.h): at time t, the pelvis translation and orientation and the
// angles of both legs in the walker's joint conventions (ct_gait_pose.h, docs/walker.md).
// The equations and their assumptions: docs/coach-bvh.md.
#ifndef CT_BVHCOACH_H
#define CT_BVHCOACH_H

#include "ct/motion/ct_bvh.h"
#include "ct/motion/ct_gait_pose.h"

// The joints that carry each segment: the pelvis, then per side (0 right, 1 left) the thigh
// (its child is the knee), shank, foot and toes. Defaults: the CMU skeleton's names.
typedef struct ct_bvhcoach_def_ {
  double start;              // s, clip time mapped to t = 0 (skips a reference first frame);
                             // default 1/120; the foot frames are calibrated at this instant
  double leg_length;         // m, the walker's thigh + shank (0.491 H); default 0.491 x 1.75
  ct_bvh_interp interp;      // between frames; default CT_BVH_SLERP
  char pelvis[CT_BVH_NAME_MAX];          // default "Hips"
  char thigh[2][CT_BVH_NAME_MAX];        // "RightHip", "LeftHip"
  char knee[2][CT_BVH_NAME_MAX];         // "RightKnee", "LeftKnee"
  char ankle[2][CT_BVH_NAME_MAX];        // "RightAnkle", "LeftAnkle"
  char toe[2][CT_BVH_NAME_MAX];          // "RightToe", "LeftToe"
} ct_bvhcoach_def;

typedef struct ct_bvhcoach_ {
  const ct_bvh* bvh;         // the clip (owned by the caller, must outlive the coach)
  ct_bvhcoach_def def;
  int j_pelvis, j_thigh[2], j_knee[2], j_ankle[2], j_toe[2];  // joint indices
  double bvh_leg;            // file units: hip-to-ankle length (thigh + shank offsets, mean)
  double scale;              // m per file unit: leg_length / bvh_leg
  double heading;            // rad: the clip's mean walking direction (about z, after the
                             // Y-up to Z-up rotation), rotated onto +x
  double world[9];           // file world -> walker world (row major): W then the heading
  double origin[3];          // file units: the hip joints' midpoint at start
  double C_pelvis[9], C_thigh[2][9], C_shank[2][9], C_foot[2][9], C_toe[2][9];
                             // anatomical frame of each segment in its joint's local frame
  double duration;           // s of clip after start
} ct_bvhcoach;

// Default definition (CMU names, start 1/120 s, slerp, leg length of the 1.75 m walker).
ct_bvhcoach_def ct_default_bvhcoach_def(void);

// Find the joints, measure the leg, the heading and the anatomical frames. Errors name the
// file and the missing joint, or a start outside the clip.
ct_status ct_bvhcoach_init(ct_bvhcoach* bc, const ct_bvh* bvh, const ct_bvhcoach_def* def,
                           char* err, int err_sz);

// The walking pose at t (s from start; clamped to [0, duration]).
ct_status ct_bvhcoach_pose(const ct_bvhcoach* bc, double t, ct_gait_pose* pose);

// The same as a ct_pose_fn (src is a const ct_bvhcoach*).
ct_status ct_bvhcoach_pose_fn(const void* src, double t, ct_gait_pose* pose);

#endif
