// ct_bvh.h: a strict BVH (Biovision hierarchy) reader and the evaluation of its joints at any
// continuous time, by interpolation between the frames. Lengths stay in the file's units;
// angles are converted to radians. Format and choices: docs/coach-bvh.md.
//
//   ct_bvh b; ct_bvh_load(&b, "clip.bvh", err, sizeof err);
//   double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
//   ct_bvh_global(&b, 0.5, CT_BVH_SLERP, R, p);      // joint frames at t = 0.5 s
//   ct_bvh_free(&b);
#ifndef CT_BVH_H
#define CT_BVH_H

#include "ct/base/ct_status.h"

#define CT_BVH_MAX_JOINTS 512   // joints (ROOT and JOINT, End Sites not counted)
#define CT_BVH_NAME_MAX 64      // bytes of a joint name, NUL included
// the Frame Time a file may give, s: 100 kHz to a frame a minute (real captures: 1/30 to
// 1/1000 s); outside it every count of frames over a span of time would overflow or vanish
#define CT_BVH_FRAME_TIME_MIN 1e-5
#define CT_BVH_FRAME_TIME_MAX 60.0

// ---------------------------------------------------------------- the file

// A channel of a joint, in the order the file lists them.
typedef enum ct_bvh_channel_ {
  CT_BVH_XPOS = 0, CT_BVH_YPOS, CT_BVH_ZPOS, CT_BVH_XROT, CT_BVH_YROT, CT_BVH_ZROT
} ct_bvh_channel;

typedef struct ct_bvh_joint_ {
  char name[CT_BVH_NAME_MAX];
  int parent;              // index of the parent joint, -1 for the root
  double offset[3];        // file units, in the parent's frame: this joint's origin
  int nchannel;            // 0..6
  ct_bvh_channel channel[6];
  int first;               // index of its first channel in a frame row
  int pos_abs;             // 1: its position channels replace the OFFSET (they stay near it
                           // over the clip), 0: they add to it (docs/coach-bvh.md)
  int has_end;             // 1 if it has an End Site
  double end[3];           // file units, in this joint's frame: the End Site
  int line;                // line of its ROOT / JOINT keyword (for messages)
} ct_bvh_joint;

typedef struct ct_bvh_ {
  char file[256];                        // name used in messages
  int njoint;
  ct_bvh_joint joint[CT_BVH_MAX_JOINTS]; // parents before children (file order)
  int nchannel;                          // values per frame row
  int nframe;                            // >= 1
  double frame_time;                     // s
  double* data;                          // (nframe x nchannel), rotations in radians (owned)
} ct_bvh;

// Read a BVH file. Every error names the file and the line (and the joint or channel where
// it applies): unknown keyword, bad channel, unbalanced braces, non-number, missing Frames or
// Frame Time (or one outside [CT_BVH_FRAME_TIME_MIN, CT_BVH_FRAME_TIME_MAX]), a row with the
// wrong number of values, truncated motion; a path that is not a readable file (a directory)
// is named with the reason. A leading UTF-8 byte order mark is skipped, and lines may end in
// LF, CR LF or CR alone. b is zeroed first; on success free it with ct_bvh_free.
ct_status ct_bvh_load(ct_bvh* b, const char* path, char* err, int err_sz);

// The same from text in memory (name is used in messages).
ct_status ct_bvh_parse(ct_bvh* b, const char* text, const char* name, char* err, int err_sz);

// Release the frame data (b may be zeroed or loaded).
void ct_bvh_free(ct_bvh* b);

// Index of the joint called name, or -1.
int ct_bvh_find(const ct_bvh* b, const char* name);

// Time of the last frame, s: (nframe - 1) x frame_time.
double ct_bvh_duration(const ct_bvh* b);

// ---------------------------------------------------------------- evaluation

// Interpolation between two frames: slerp of each joint's local rotation (and linear
// translation), or linear on the channel values (Euler angles) before composing them.
typedef enum ct_bvh_interp_ { CT_BVH_SLERP = 0, CT_BVH_LINEAR = 1 } ct_bvh_interp;

// Local frame of every joint at time t (s; clamped to [0, duration]): rotation R (row major,
// child to parent) and origin p (file units, in the parent's frame: offset + position
// channels, or the position channels alone where they replace the offset, pos_abs), so that x_parent = p + R x_joint. The rotation channels compose in their listed
// order, R = R_c1 R_c2 R_c3 (for "Zrotation Yrotation Xrotation": Rz Ry Rx).
void ct_bvh_local(const ct_bvh* b, double t, ct_bvh_interp interp,
                  double R[][9], double p[][3]);

// Global (world) frames of every joint at time t: R child to world, p the joint's origin in
// the file's world (file units).
void ct_bvh_global(const ct_bvh* b, double t, ct_bvh_interp interp,
                   double R[][9], double p[][3]);

#endif
