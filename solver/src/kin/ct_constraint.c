// ct_constraint.c: scalar measures of a state and constraint rows built on them.
#include "ct/kin/ct_constraint.h"

#include <math.h>

// ---------------------------------------------------------------- measures

// world coordinate `axis` of a site and its Jacobian row over every dof
static void site_axis_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                         mjtNum* jac_full, mjtNum* scratch) {
  const ct_site_axis* sa = (const ct_site_axis*)ctx;
  *value = d->site_xpos[3 * sa->site + sa->axis];
  if (jac_full) ct_site_jac_axis(m, d, sa->site, sa->axis, NULL, NULL, jac_full, scratch);
}

ct_measure ct_measure_site_axis(const ct_site_axis* sa) {
  ct_measure me;
  me.fn = site_axis_fn;
  me.ctx = sa;
  return me;
}

void ct_body_point_pos(const mjData* d, const ct_body_point* bp, double pos[3]) {
  const mjtNum* x = d->xpos + 3 * bp->body;
  const mjtNum* R = d->xmat + 9 * bp->body;
  for (int i = 0; i < 3; i++)
    pos[i] = x[i] + R[3 * i] * bp->pos[0] + R[3 * i + 1] * bp->pos[1] + R[3 * i + 2] * bp->pos[2];
}

static void body_point_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                          mjtNum* jac_full, mjtNum* scratch) {
  const ct_body_point* bp = (const ct_body_point*)ctx;
  double p[3];
  ct_body_point_pos(d, bp, p);
  *value = p[bp->axis];
  if (jac_full) {
    // the translational Jacobian of the world point on its body (mj_comPos done), one row
    mj_jac(m, d, scratch, NULL, p, bp->body);
    for (int k = 0; k < m->nv; k++) jac_full[k] = scratch[bp->axis * m->nv + k];
  }
}

ct_measure ct_measure_body_point(const ct_body_point* bp) {
  ct_measure me;
  me.fn = body_point_fn;
  me.ctx = bp;
  return me;
}

static void body_dir_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                        mjtNum* jac_full, mjtNum* scratch) {
  const ct_body_dir* bd = (const ct_body_dir*)ctx;
  double p[3];
  ct_body_point_pos(d, &bd->pt, p);
  *value = bd->n[0] * p[0] + bd->n[1] * p[1] + bd->n[2] * p[2] + bd->off;
  if (jac_full) {
    mj_jac(m, d, scratch, NULL, p, bd->pt.body);
    for (int k = 0; k < m->nv; k++)
      jac_full[k] = bd->n[0] * scratch[k] + bd->n[1] * scratch[m->nv + k] +
                    bd->n[2] * scratch[2 * m->nv + k];
  }
}

ct_measure ct_measure_body_dir(const ct_body_dir* bd) {
  ct_measure me;
  me.fn = body_dir_fn;
  me.ctx = bd;
  return me;
}

// coordinate of a hinge or slide joint; its Jacobian row is the unit vector of its dof
static void joint_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                     mjtNum* jac_full, mjtNum* scratch) {
  const ct_joint_coord* jc = (const ct_joint_coord*)ctx;
  int t = m->jnt_type[jc->joint];
  (void)scratch;
  if (t != mjJNT_HINGE && t != mjJNT_SLIDE) {
    // a free or ball joint has no single coordinate: the solver reports it as numeric
    *value = NAN;
    if (jac_full) mju_zero(jac_full, m->nv);
    return;
  }
  *value = d->qpos[m->jnt_qposadr[jc->joint]];
  if (jac_full) {
    mju_zero(jac_full, m->nv);
    jac_full[m->jnt_dofadr[jc->joint]] = 1.0;
  }
}

ct_measure ct_measure_joint(const ct_joint_coord* jc) {
  ct_measure me;
  me.fn = joint_fn;
  me.ctx = jc;
  return me;
}

// ---------------------------------------------------------------- constraint rows

void ct_con_eval(const ct_con* con, double xc, double xt, ctu_transition* out) {
  if (con->kind == CT_CON_EQ)
    ctu_eq_eval(&con->eq, xc, xt, out, NULL, NULL);
  else
    ctu_ineq_eval(&con->ineq, xc, xt, out);
}

// trainee beyond the limit of one inequality by more than its tolerance
static int ineq_violated(const ctu_ineq_def* def, double xt) {
  int side = def->side < 0 ? -1 : 1;
  return side * (xt - def->ti) < -def->tol;
}

int ct_con_violated(const ct_con* con, double xt) {
  ctu_ineq_def lo, hi;
  // a non-finite value never satisfies a constraint
  if (!isfinite(xt)) return 1;
  if (con->kind != CT_CON_EQ) return ineq_violated(&con->ineq, xt);
  ctu_eq_sides(&con->eq, &lo, &hi);
  return ineq_violated(&lo, xt) || ineq_violated(&hi, xt);
}
