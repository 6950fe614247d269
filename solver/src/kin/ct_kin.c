#include "ct/kin/ct_kin.h"

#include <stdio.h>
#include <string.h>

// ---------------------------------------------------------------- chains

// number of dofs of a joint (6 free, 3 ball, 1 hinge or slide)
static int joint_ndof(const mjModel* m, int jnt) {
  switch (m->jnt_type[jnt]) {
    case mjJNT_FREE: return 6;
    case mjJNT_BALL: return 3;
    default: return 1;
  }
}

// insertion sort of the dof indices: MuJoCo numbers dofs depth-first, so ascending order is
// tree order (a parent's dofs before its children's)
static void sort_dofs(ct_chain* chain) {
  int i, j, v;
  for (i = 1; i < chain->ndof; i++) {
    v = chain->dof[i];
    for (j = i - 1; j >= 0 && chain->dof[j] > v; j--) chain->dof[j + 1] = chain->dof[j];
    chain->dof[j + 1] = v;
  }
}

ct_status ct_chain_from_joints(ct_chain* chain, const mjModel* m, const char* const* joints,
                               int njoints, char* err, int err_sz) {
  int i, k, jnt, adr, n;
  if (!chain || !m || njoints < 0 || (njoints > 0 && !joints)) {
    if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "chain from joints: invalid argument");
    return CT_ERR_ARG;
  }
  chain->ndof = 0;
  for (i = 0; i < njoints; i++) {
    // resolve the name
    jnt = joints[i] ? mj_name2id(m, mjOBJ_JOINT, joints[i]) : -1;
    if (jnt < 0) {
      if (err && err_sz > 0)
        snprintf(err, (size_t)err_sz, "unknown joint '%s'", joints[i] ? joints[i] : "(null)");
      chain->ndof = 0;
      return CT_ERR_ARG;
    }
    adr = m->jnt_dofadr[jnt];
    n = joint_ndof(m, jnt);
    // a joint named twice is a configuration mistake, not something to merge silently
    if (ct_chain_has(chain, adr)) {
      if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "joint '%s' named twice", joints[i]);
      chain->ndof = 0;
      return CT_ERR_ARG;
    }
    if (chain->ndof + n > CT_CHAIN_MAX_DOF) {
      if (err && err_sz > 0)
        snprintf(err, (size_t)err_sz, "joint '%s': chain longer than %d dofs", joints[i],
                 CT_CHAIN_MAX_DOF);
      chain->ndof = 0;
      return CT_ERR_SIZE;
    }
    for (k = 0; k < n; k++) chain->dof[chain->ndof++] = adr + k;
  }
  sort_dofs(chain);
  return CT_OK;
}

ct_status ct_chain_from_bodies(ct_chain* chain, const mjModel* m, int base, int tip,
                               char* err, int err_sz) {
  int b, k, n, adr;
  if (!chain || !m || base < 0 || base >= m->nbody || tip < 0 || tip >= m->nbody) {
    if (err && err_sz > 0)
      snprintf(err, (size_t)err_sz, "chain from bodies: invalid body ids base %d, tip %d", base,
               tip);
    return CT_ERR_ARG;
  }
  chain->ndof = 0;
  // walk from the tip up to the base, collecting each body's own dofs
  for (b = tip; b != base; b = m->body_parentid[b]) {
    if (b == 0) {
      const char* bn = mj_id2name(m, mjOBJ_BODY, base);
      const char* tn = mj_id2name(m, mjOBJ_BODY, tip);
      if (err && err_sz > 0)
        snprintf(err, (size_t)err_sz, "body '%s' (%d) is not an ancestor of body '%s' (%d)",
                 bn ? bn : "", base, tn ? tn : "", tip);
      chain->ndof = 0;
      return CT_ERR_ARG;
    }
    n = m->body_dofnum[b];
    adr = m->body_dofadr[b];
    if (chain->ndof + n > CT_CHAIN_MAX_DOF) {
      if (err && err_sz > 0)
        snprintf(err, (size_t)err_sz, "body path: chain longer than %d dofs", CT_CHAIN_MAX_DOF);
      chain->ndof = 0;
      return CT_ERR_SIZE;
    }
    for (k = 0; k < n; k++) chain->dof[chain->ndof++] = adr + k;
  }
  sort_dofs(chain);
  return CT_OK;
}

int ct_chain_has(const ct_chain* chain, int dof) {
  int k;
  for (k = 0; k < chain->ndof; k++)
    if (chain->dof[k] == dof) return 1;
  return 0;
}

// ---------------------------------------------------------------- state

void ct_kin_forward(const mjModel* m, mjData* d) {
  // global poses, then subtree coms and cdof, which mj_jacSite reads
  mj_kinematics(m, d);
  mj_comPos(m, d);
}

void ct_qpos_diff(const mjModel* m, mjtNum* dq, const mjtNum* qpos_from, const mjtNum* qpos_to) {
  mj_differentiatePos(m, dq, 1.0, qpos_from, qpos_to);
}

void ct_qpos_integrate(const mjModel* m, mjtNum* qpos, const mjtNum* qvel) {
  mj_integratePos(m, qpos, qvel, 1.0);
  // guard the unit norm of free and ball quaternions against round-off drift
  mj_normalizeQuat(m, qpos);
}

// ---------------------------------------------------------------- points and Jacobians

void ct_site_pos(const mjModel* m, const mjData* d, int site, mjtNum pos[3]) {
  (void)m;
  pos[0] = d->site_xpos[3 * site + 0];
  pos[1] = d->site_xpos[3 * site + 1];
  pos[2] = d->site_xpos[3 * site + 2];
}

void ct_site_jac(const mjModel* m, const mjData* d, int site, const ct_chain* chain,
                 mjtNum* jac, mjtNum* scratch) {
  int r, k, nv = m->nv, n = chain->ndof;
  // full 3 x nv translational Jacobian, then the chain's columns
  mj_jacSite(m, d, scratch, NULL, site);
  for (r = 0; r < 3; r++)
    for (k = 0; k < n; k++) jac[r * n + k] = scratch[r * nv + chain->dof[k]];
}

void ct_site_jac_axis(const mjModel* m, const mjData* d, int site, int axis,
                      const ct_chain* chain, mjtNum* row, mjtNum* full_row, mjtNum* scratch) {
  int k, nv = m->nv;
  const mjtNum* src = scratch + axis * nv;
  mj_jacSite(m, d, scratch, NULL, site);
  if (row)
    for (k = 0; k < chain->ndof; k++) row[k] = src[chain->dof[k]];
  if (full_row) memcpy(full_row, src, sizeof(mjtNum) * (size_t)nv);
}
