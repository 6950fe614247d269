// ct_kin.h: kinematics through MuJoCo. The COACH and the TRAINEE are two mjData of one
// mjModel; positions and Jacobians come from MuJoCo (mj_kinematics, then mj_comPos before
// mj_jacSite). A chain is a chosen subset of degrees of freedom (indices into qvel, nv);
// free and ball joints are handled through mj_differentiatePos / mj_integratePos, so the
// root can join a chain.
#ifndef CT_KIN_H
#define CT_KIN_H

#include <mujoco/mujoco.h>
#include "ct/base/ct_status.h"

#define CT_CHAIN_MAX_DOF 32

// ---------------------------------------------------------------- chains
typedef struct ct_chain_ {
  int ndof;                    // number of degrees of freedom in the chain
  int dof[CT_CHAIN_MAX_DOF];   // their indices in qvel (0..nv-1), in tree order
} ct_chain;

// Chain of the named joints (every dof of each joint: 6 free, 3 ball, 1 hinge/slide).
// On error writes a message naming the joint into err (err_sz bytes).
ct_status ct_chain_from_joints(ct_chain* chain, const mjModel* m, const char* const* joints,
                               int njoints, char* err, int err_sz);

// Chain of every dof on the path from body `tip` up to, but excluding, body `base`'s own
// joints (base = 0, the world, takes the whole path including a free root).
ct_status ct_chain_from_bodies(ct_chain* chain, const mjModel* m, int base, int tip,
                               char* err, int err_sz);

// 1 if dof index (0..nv-1) belongs to the chain.
int ct_chain_has(const ct_chain* chain, int dof);

// ---------------------------------------------------------------- state
// Positions of all bodies and sites, and the com quantities mj_jacSite needs.
void ct_kin_forward(const mjModel* m, mjData* d);

// dq (nv) such that integrating qpos_from by dq over unit time gives qpos_to.
void ct_qpos_diff(const mjModel* m, mjtNum* dq, const mjtNum* qpos_from, const mjtNum* qpos_to);

// qpos <- qpos integrated by qvel (nv) over unit time (quaternions stay normalised).
void ct_qpos_integrate(const mjModel* m, mjtNum* qpos, const mjtNum* qvel);

// ---------------------------------------------------------------- points and Jacobians
// World position of a site (after ct_kin_forward).
void ct_site_pos(const mjModel* m, const mjData* d, int site, mjtNum pos[3]);

// Translational Jacobian of a site restricted to a chain: jac (3 x chain->ndof, row-major).
// scratch must hold 3*nv values.
void ct_site_jac(const mjModel* m, const mjData* d, int site, const ct_chain* chain,
                 mjtNum* jac, mjtNum* scratch);

// One row (axis 0,1,2 = x,y,z) of the site Jacobian over the chain: row (chain->ndof).
// Also returns the full row over all nv dofs in full_row if not NULL. scratch: 3*nv.
void ct_site_jac_axis(const mjModel* m, const mjData* d, int site, int axis,
                      const ct_chain* chain, mjtNum* row, mjtNum* full_row, mjtNum* scratch);

#endif
