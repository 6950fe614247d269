// ct_bvhskel.h: the humanoid skeleton of a BVH clip (ct_bvh.h), found by its shape, with the
// joint names as hints only: which joint carries the pelvis, each leg's thigh, knee, ankle and
// toe, the trunk and each arm's shoulder, elbow and wrist; which axis of the file is up, where
// the skeleton faces, the file's unit, and the leading frames that are a reference pose (a T
// or A pose and the frames where the body settles from it). Any role can be named explicitly
// (ct_bvhskel_def.map, the config's coach.bvh_map). The algorithm and its thresholds:
// docs/coach-bvh.md, "Finding the skeleton".
//
//   ct_bvhskel_def d = ct_default_bvhskel_def();
//   ct_bvhskel sk;
//   if (ct_bvhskel_find(&sk, &bvh, &d, err, sizeof err) != CT_OK) ...  // err lists candidates
//   int knee = sk.joint[CT_BVHROLE_LEG(CT_LEFT, CT_BVHLEG_KNEE)];
#ifndef CT_BVHSKEL_H
#define CT_BVHSKEL_H

#include "ct/base/ct_status.h"
#include "ct/motion/ct_bvh.h"

// ---------------------------------------------------------------- the roles

// The roles, (id, name of coach.bvh_map's key, required). Per side the legs (thigh: the joint
// at the hip that turns the thigh; knee; ankle; toe, optional) and the arms (shoulder: the
// joint at the shoulder that turns the upper arm; elbow; wrist). The trunk and the arms are
// optional as a whole: a clip without them keeps the walker's trunk upright and arms down.
#define CT_BVHROLE_LIST(X)                                  \
  X(CT_BVHROLE_PELVIS, "pelvis", 1)                         \
  X(CT_BVHROLE_R_THIGH, "right_thigh", 1)                   \
  X(CT_BVHROLE_R_KNEE, "right_knee", 1)                     \
  X(CT_BVHROLE_R_ANKLE, "right_ankle", 1)                   \
  X(CT_BVHROLE_R_TOE, "right_toe", 0)                       \
  X(CT_BVHROLE_L_THIGH, "left_thigh", 1)                    \
  X(CT_BVHROLE_L_KNEE, "left_knee", 1)                      \
  X(CT_BVHROLE_L_ANKLE, "left_ankle", 1)                    \
  X(CT_BVHROLE_L_TOE, "left_toe", 0)                        \
  X(CT_BVHROLE_TRUNK, "trunk", 0)                           \
  X(CT_BVHROLE_R_SHOULDER, "right_shoulder", 0)             \
  X(CT_BVHROLE_R_ELBOW, "right_elbow", 0)                   \
  X(CT_BVHROLE_R_WRIST, "right_wrist", 0)                   \
  X(CT_BVHROLE_L_SHOULDER, "left_shoulder", 0)              \
  X(CT_BVHROLE_L_ELBOW, "left_elbow", 0)                    \
  X(CT_BVHROLE_L_WRIST, "left_wrist", 0)

typedef enum ct_bvhrole_ {
#define CT_BVHROLE_ENUM_(id, name, req) id,
  CT_BVHROLE_LIST(CT_BVHROLE_ENUM_)
#undef CT_BVHROLE_ENUM_
  CT_BVHROLE_N
} ct_bvhrole;

// The leg's roles in chain order, and the arm's.
enum { CT_BVHLEG_THIGH = 0, CT_BVHLEG_KNEE, CT_BVHLEG_ANKLE, CT_BVHLEG_TOE };
enum { CT_BVHARM_SHOULDER = 0, CT_BVHARM_ELBOW, CT_BVHARM_WRIST };
#define CT_BVHROLE_LEG(side, k) (CT_BVHROLE_R_THIGH + 4 * (side) + (k))     // side 0 right, 1 left
#define CT_BVHROLE_ARM(side, k) (CT_BVHROLE_R_SHOULDER + 3 * (side) + (k))

// The role names (coach.bvh_map's keys) in enum order, NULL-terminated; the index of a name,
// or -1.
extern const char* const ct_bvhrole_names[];
int ct_bvhrole_find(const char* name);

// ---------------------------------------------------------------- warnings

// What makes a skeleton found look like no humanoid, (id, code): a second pair of leg-like
// chains as long as the legs and reaching as low as the feet (a quadruped), the pelvis to the
// shoulders far from the up found from the legs (a horizontal spine: a quadruped, a figure
// lying or bent over). Warnings, not errors: the coach still runs on the roles found.
// Thresholds and texts: docs/coach-bvh.md, "Warnings".
#define CT_BVHWARN_LIST(X)                         \
  X(CT_BVHWARN_FOUR_LEGS, "four_legs")             \
  X(CT_BVHWARN_SPINE_TILTED, "spine_not_upright")

typedef enum ct_bvhwarn_ {
#define CT_BVHWARN_ENUM_(id, code) id,
  CT_BVHWARN_LIST(CT_BVHWARN_ENUM_)
#undef CT_BVHWARN_ENUM_
  CT_BVHWARN_N
} ct_bvhwarn;

// The codes in enum order, NULL-terminated.
extern const char* const ct_bvhwarn_codes[];

// ---------------------------------------------------------------- detection

#define CT_BVHSKEL_WHY 200   // bytes of one role's explanation
#define CT_BVHSKEL_WARN 400  // bytes of one warning's text

typedef struct ct_bvhskel_def_ {
  char map[CT_BVHROLE_N][CT_BVH_NAME_MAX];  // a joint name per role, overriding detection for
                                            // that role; "" (default): found by shape
} ct_bvhskel_def;

// A point of the skeleton: the origin of a joint (end = 0) or its End Site (end = 1).
typedef struct ct_bvhpoint_ {
  int joint;
  int end;
} ct_bvhpoint;

typedef struct ct_bvhskel_ {
  int joint[CT_BVHROLE_N];     // the joint of each role, -1 absent (an optional role)
  int carrier[CT_BVHROLE_N];   // the joint whose frame carries the segment that starts at the
                               // role: the last joint before the next role's (the role's own
                               // when nothing lies between), so the rotations of twist, roll
                               // and helper joints in between are composed into it
  ct_bvhpoint tip[2];          // per side (0 right, 1 left): the end of the foot's longest
                               // chain (toe tip: an End Site, or a leaf joint)
  int has_toe[2];              // 1 when the toe role exists
  int has_upper;               // 1 when the trunk and both arms exist
  int named[CT_BVHROLE_N];     // 1 when the role came from the map (JSON: "from_map")
  int name_agrees[CT_BVHROLE_N];  // 1 when the joint's name says that role ("; the name agrees")
  char why[CT_BVHROLE_N][CT_BVHSKEL_WHY];  // how each role was found
  int up_axis, up_sign;        // the file's up: axis 0 X, 1 Y, 2 Z, sign +-1
  double up[3];                // the same as a unit vector (file axes)
  double up_deviation;         // rad, between the mean leg direction and -up
  double facing[3];            // file axes, unit, horizontal: where the feet point at the start
  double leg;                  // file units: hip-to-knee plus knee-to-ankle, mean of both legs
  double lr_agreement;         // share of the sampled frames where the left leg is on the left
  int unit;                    // index into ct_bvhskel_units: the file's unit as guessed
  int ref_frames;              // leading frames that are a reference pose or its settling
  char ref_why[320];          // why (or why not)
  unsigned warnings;           // bit set: 1u << w for each warning w (ct_bvhwarn) raised
  char warning[CT_BVHWARN_N][CT_BVHSKEL_WARN];  // the text of each raised warning, "" else
} ct_bvhskel;

// The units a file's lengths are guessed in: (name, metres per unit), NULL-terminated.
typedef struct ct_bvhskel_unit_ {
  const char* name;
  double metres;
} ct_bvhskel_unit;
extern const ct_bvhskel_unit ct_bvhskel_units[];

// Default definition: every role found by shape.
ct_bvhskel_def ct_default_bvhskel_def(void);

// Find the skeleton of clip b. Errors (CT_ERR_MODEL) name the role that could not be decided
// and list its candidates (joint names) with how to name one in coach.bvh_map; a map entry
// that names no joint of the file, or that a role after it is not below, is CT_ERR_CONFIG
// naming the entry ("bvh_map.ROLE: ..."). err: "file: message". A skeleton found that looks
// like no humanoid is CT_OK with sk->warnings set.
ct_status ct_bvhskel_find(ct_bvhskel* sk, const ct_bvh* b, const ct_bvhskel_def* def, char* err,
                          int err_sz);

// The world position (file units) of point pt from the global frames R, p of ct_bvh_global.
void ct_bvhskel_point(const ct_bvh* b, ct_bvhpoint pt, const double R[][9], const double p[][3],
                      double out[3]);

// The name of an axis and sign, "+Y", "-Z", ...
const char* ct_bvhskel_axis_name(int axis, int sign);

// The name of the file axis nearest to direction v (file axes), "+Z", ...
const char* ct_bvhskel_nearest_axis(const double v[3]);

// ---------------------------------------------------------------- the report

struct cJSON;

// What was found, as JSON (caller deletes; NULL when out of memory): the clip (frames, frame
// time, duration, joints, channels), the unit guessed with the leg length in file units and
// in metres, the up axis and the legs' deviation from it, the facing, the reference-pose
// frames and why, per role {"joint", "carrier", "why"} (joint null when absent), and the
// warnings as a list of {"code", "text"} (empty for a humanoid). `ct bvh-info --json` prints
// it and a BVH run's run.json records it (diagnostics.bvh_skeleton).
struct cJSON* ct_bvhskel_json(const ct_bvhskel* sk, const ct_bvh* b);

#endif
