// ct_constraint.h: constraints as data. A constraint row is a scalar MEASURE of a state
// (value and Jacobian row, e.g. the height of a site) with an inequality or equality
// definition (ct_transition.h). New kinds of constraints (orientation of a held glass, joint
// limits, terrain height under a point) plug in as new measures: the solver never changes.
#ifndef CT_CONSTRAINT_H
#define CT_CONSTRAINT_H

#include <mujoco/mujoco.h>
#include "ct/kin/ct_kin.h"
#include "ct/math/ct_transition.h"

// ---------------------------------------------------------------- measures
// A measure writes the scalar value of a state d (after ct_kin_forward) and, when jac_full is
// not NULL, its Jacobian row over all nv dofs. scratch holds at least 3*nv values.
typedef void (*ct_measure_fn)(const void* ctx, const mjModel* m, const mjData* d,
                              double* value, mjtNum* jac_full, mjtNum* scratch);

typedef struct ct_measure_ {
  ct_measure_fn fn;   // evaluation
  const void* ctx;    // its parameters (owned by the caller, outlives the measure)
} ct_measure;

// Parameters of the built-in site-coordinate measure.
typedef struct ct_site_axis_ {
  int site;   // site id
  int axis;   // 0, 1, 2 = world x, y, z
} ct_site_axis;

// Measure of a world coordinate of a site (height of a foot point for axis 2).
ct_measure ct_measure_site_axis(const ct_site_axis* sa);

// Parameters of the built-in body-point measure: a point fixed in a body (a vertex of a foot
// geom, say), in the body's frame.
typedef struct ct_body_point_ {
  int body;        // body id
  double pos[3];   // m, the point in the body frame
  int axis;        // 0, 1, 2 = world x, y, z
} ct_body_point;

// World position of a body point (after ct_kin_forward or mj_kinematics).
void ct_body_point_pos(const mjData* d, const ct_body_point* bp, double pos[3]);

// Measure of a world coordinate of a body point (Jacobian through mj_jac at the point).
ct_measure ct_measure_body_point(const ct_body_point* bp);

// Parameters of the measure of a body point along a world direction: n . p(q) + off (m). The
// walking case study's collision rows (ct_walk.h, CT_GEOMETRY_COLLISION): p the deepest point of
// a sole in a MuJoCo contact, n the ground's normal there, off so that the value is the
// signed distance to the ground's tangent plane.
typedef struct ct_body_dir_ {
  ct_body_point pt;   // the point (pt.axis unused)
  double n[3];        // unit direction, world
  double off;         // m
} ct_body_dir;

// Measure of n . p + off, Jacobian n^T J_p (mj_jac at the point).
ct_measure ct_measure_body_dir(const ct_body_dir* bd);

// Parameters of the built-in joint measure: the coordinate of a hinge or slide joint.
typedef struct ct_joint_coord_ {
  int joint;   // joint id (hinge or slide; another type gives a NaN value)
} ct_joint_coord;

// Measure of a joint's coordinate, qpos[jnt_qposadr] (rad for a hinge, m for a slide), with
// the Jacobian row the unit vector of its dof (jnt_dofadr). The joint limits of the walking
// case study are inequality rows on it (docs/walking.md).
ct_measure ct_measure_joint(const ct_joint_coord* jc);

// ---------------------------------------------------------------- constraint rows
typedef enum ct_con_kind_ { CT_CON_INEQ = 0, CT_CON_EQ = 1 } ct_con_kind;

typedef struct ct_con_ {
  ct_con_kind kind;     // inequality or equality
  ctu_ineq_def ineq;     // used when kind == CT_CON_INEQ
  ctu_eq_def eq;         // used when kind == CT_CON_EQ
  ct_measure measure;   // the constrained scalar
} ct_con;

// Transition of a constraint for coach value xc and trainee value xt (either kind).
void ct_con_eval(const ct_con* con, double xc, double xt, ctu_transition* out);

// 1 if the trainee value xt violates the constraint beyond its tolerance (an equality: either
// side of its band); a non-finite xt counts as violated.
int ct_con_violated(const ct_con* con, double xt);

#endif
