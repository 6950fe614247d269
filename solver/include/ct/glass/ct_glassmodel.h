// ct_glassmodel.h: the structure of the paper's second example (section 3.3), a 7-dof arm
// fixed to the world (shoulder 3 hinges, elbow, forearm pronation, wrist 2 hinges) holding a
// glass (a cylinder) whose axis is the local z of the site "glass"; its MJCF and the ids of
// its names. The tilt measures and the coach: ct_glass.h; the experiment: ct/exp/ct_glassexp.h.
#ifndef CT_GLASSMODEL_H
#define CT_GLASSMODEL_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_status.h"
#include "ct/kin/ct_kin.h"

#define CT_GLASS_NJOINT 7

// Joint names of the arm, in tree (dof) order.
extern const char* const ct_glass_joint_names[CT_GLASS_NJOINT];

// ---------------------------------------------------------------- the model
typedef struct ct_glass_arm_def_ {
  double upper_arm;     // m, shoulder to elbow (hanging down at q = 0); default 0.30
  double forearm;       // m, elbow to wrist (pointing forward, +x, at q = 0); default 0.26
  double hand;          // m, wrist to the glass's wall (its axis is at hand + glass_radius); default 0.08
  double glass_radius;  // m; default 0.035
  double glass_height;  // m; default 0.12
} ct_glass_arm_def;

// Default arm.
ct_glass_arm_def ct_default_glass_arm_def(void);

// Write the MJCF of the arm into buf (buf_sz bytes). At q = 0 the elbow is bent by 90 deg,
// the forearm points along +x and the glass stands upright. Returns CT_ERR_SIZE when buf is
// too small, CT_ERR_RANGE for a non-positive or non-finite length.
ct_status ct_glass_xml(const ct_glass_arm_def* def, char* buf, int buf_sz);

// Compile the arm (NULL and a message in err on failure).
mjModel* ct_glass_load(const ct_glass_arm_def* def, char* err, int err_sz);

// ---------------------------------------------------------------- the names
// Ids of a model carrying the arm's names.
typedef struct ct_glass_map_ {
  int site;                      // site "glass" (at the glass's centre, z = its axis)
  int hand_body;                 // body "hand" (its origin is the wrist)
  int qadr[CT_GLASS_NJOINT];     // qpos address of each joint
  ct_chain chain;                // the 7 arm dofs
} ct_glass_map;

// Look up the names; a missing one is CT_ERR_MODEL with its name in err.
ct_status ct_glass_map_init(ct_glass_map* map, const mjModel* m, char* err, int err_sz);

#endif
