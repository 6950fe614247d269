// ct_body.h: a body from the data. A skeleton's own segment lengths in metres, from whatever
// measured them (a BVH clip's OFFSETs: ct_body_from_bvh; an OpenSim model's segments next),
// become the walker definition's segments and its stature (ct_walker.h, ct_walker_segments):
// the walker is then that skeleton's body, and de Leva's masses (ct_anthro.h) follow its
// stature. What the data does not give keeps the model's fractions (docs/walker.md, "The body
// from the clip").
//
//   ct_body_lengths L;
//   ct_body_from_bvh(&L, &bvh, &skel, err, sizeof err);   // or any other source
//   ct_walker_def w = ct_default_walker_def();
//   if (ct_body_walker(&L, &w, err, sizeof err) != CT_OK) ...  // w.segments, w.height set
#ifndef CT_BODY_H
#define CT_BODY_H

#include "ct/base/ct_status.h"
#include "ct/motion/ct_bvh.h"
#include "ct/motion/ct_bvhskel.h"
#include "ct/walk/ct_walker.h"

// A skeleton's segment lengths, m; 0 = not given. Per side [0] right, [1] left.
typedef struct ct_body_lengths_ {
  double thigh[2];          // hip joint to knee joint (required, both or one side)
  double shank[2];          // knee joint to ankle joint (required)
  double foot_forward[2];   // ankle joint to toe joint
  double toes[2];           // toe joint to toe tip
  double foot[2];           // ankle joint to toe tip, when no toe joint is given
  double heel_back[2];      // heel behind the ankle joint
  double ankle_height[2];   // ankle joint above the sole
  double hip_width;         // between the hip joints
  double torso;             // hip joints' midpoint to the shoulder joints' midpoint
  double shoulder_width;    // between the shoulder joints
  double upper_arm[2];      // shoulder joint to elbow joint
  double forearm[2];        // elbow joint to wrist joint
} ct_body_lengths;

// Each segment of the walker may lie within these multiples of the model's length at the
// stature found; a length outside (a role found at a clavicle, a helper bone) takes the
// model's, and err says which (ct_body_walker).
#define CT_BODY_RATIO_MIN (1.0 / 3.0)
#define CT_BODY_RATIO_MAX 3.0

// The walker's segments and stature from the lengths: the two sides averaged (one side alone
// when only it is given); stature H = (thigh + shank) / CT_WALKER_F_LEG, so that every part
// the data does not give (head, neck, hand, lumbar joint, radii) keeps the model's
// proportion to the legs; what is not given takes the model's fraction: the heel
// CT_WALKER_L_HEEL of the foot, a toe-less foot split at CT_WALKER_L_FORWARD : CT_WALKER_L_TOES,
// toes not given (a toe joint whose End Site is at its origin) CT_WALKER_L_TOES /
// CT_WALKER_L_FORWARD of the foot ahead of the ankle,
// the ankle CT_WALKER_F_ANKLE / CT_WALKER_F_LEG of the leg, widths, trunk and arms their
// CT_WALKER_F_* of H. Sets def->segments (every one, explicitly), def->height = H and
// def->body = CT_WALKER_BODY_CLIP; the caricatures of def are kept. A segment outside the
// ratios takes the model's: CT_OK with a warning naming it in err ("" when none).
// CT_ERR_RANGE when the stature is outside walker.height's range (or no leg is given).
ct_status ct_body_walker(const ct_body_lengths* in, ct_walker_def* def, char* err, int err_sz);

// The lengths of a BVH clip's skeleton, m: each segment the sum of the OFFSET norms along the
// chain between its roles' joints (thigh -> knee, knee -> ankle, ankle -> toe, toe -> the
// foot's tip, shoulder -> elbow, elbow -> wrist), times the unit's metres (sk->unit,
// ct_bvhskel_units); the widths and the torso between the roles' joints in the rest pose (the
// OFFSETs composed without rotation). No heel nor ankle height (a clip has none).
// CT_ERR_MODEL when a role's joint is not below the one before it.
ct_status ct_body_from_bvh(ct_body_lengths* out, const ct_bvh* b, const ct_bvhskel* sk, char* err,
                           int err_sz);

#endif
