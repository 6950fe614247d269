// test_constraint.c: the site-axis measure, dispatch of constraint rows, violation tests
// (ct_constraint.h).
#include <math.h>
#include <string.h>

#include "ct/kin/ct_constraint.h"
#include "ct/kin/ct_model.h"
#include "ct_test.h"
#include "ct_test_models.h"

// the measure's value and Jacobian row are the site's coordinate and MuJoCo's Jacobian row
static void test_measure(const mjModel* m) {
  mjData* d = mj_makeData(m);
  ct_site_axis sa;
  ct_measure me;
  mjtNum jrow[16], jref[16], scratch[3 * 16], pos[3];
  double value = 0;
  int k, ax;

  CT_CHECK(m->nv <= 16);
  d->qpos[7] = 0.3;   // hip
  d->qpos[8] = -0.6;  // knee
  d->qpos[9] = 0.2;   // ankle
  ct_kin_forward(m, d);
  sa.site = mj_name2id(m, mjOBJ_SITE, "toe");
  for (ax = 0; ax < 3; ax++) {
    sa.axis = ax;
    me = ct_measure_site_axis(&sa);
    CT_CHECK(me.ctx == &sa && me.fn != NULL);
    me.fn(me.ctx, m, d, &value, jrow, scratch);
    ct_site_pos(m, d, sa.site, pos);
    CT_CHECK(value == pos[ax]);
    ct_site_jac_axis(m, d, sa.site, ax, NULL, NULL, jref, scratch);
    for (k = 0; k < m->nv; k++) CT_CHECK(jrow[k] == jref[k]);
    // the value alone (no Jacobian wanted)
    value = -1;
    me.fn(me.ctx, m, d, &value, NULL, scratch);
    CT_CHECK(value == pos[ax]);
  }
  // the height of the toe responds to the root's vertical translation one to one
  sa.axis = 2;
  me.fn(me.ctx, m, d, &value, jrow, scratch);
  CT_CHECK_NEAR(jrow[2], 1.0, 1e-12);
  mj_deleteData(d);
}

// the body-direction measure (ct_measure_body_dir): n . p + off, its Jacobian against central
// differences of the value over every dof
static void test_body_dir(const mjModel* m) {
  mjData* d = mj_makeData(m);
  ct_body_dir bd;
  ct_measure me;
  mjtNum jrow[16], scratch[3 * 16], dq[16];
  double value, p[3], vp, vm, worst = 0;
  const double h = 1e-6;
  d->qpos[7] = 0.3;
  d->qpos[8] = -0.6;
  d->qpos[9] = 0.2;
  ct_kin_forward(m, d);
  bd.pt.body = m->site_bodyid[mj_name2id(m, mjOBJ_SITE, "toe")];
  bd.pt.pos[0] = 0.05;
  bd.pt.pos[1] = -0.02;
  bd.pt.pos[2] = 0.01;
  bd.pt.axis = 2;
  bd.n[0] = 0.6;
  bd.n[1] = 0.0;
  bd.n[2] = 0.8;
  bd.off = 0.25;
  me = ct_measure_body_dir(&bd);
  me.fn(me.ctx, m, d, &value, jrow, scratch);
  ct_body_point_pos(d, &bd.pt, p);
  CT_CHECK_NEAR(value, 0.6 * p[0] + 0.8 * p[2] + 0.25, 1e-15);
  for (int k = 0; k < m->nv; k++) {
    mjData* e = mj_makeData(m);
    memset(dq, 0, sizeof(dq));
    dq[k] = h;
    mju_copy(e->qpos, d->qpos, m->nq);
    mj_integratePos(m, e->qpos, dq, 1.0);
    ct_kin_forward(m, e);
    me.fn(me.ctx, m, e, &vp, NULL, scratch);
    dq[k] = -h;
    mju_copy(e->qpos, d->qpos, m->nq);
    mj_integratePos(m, e->qpos, dq, 1.0);
    ct_kin_forward(m, e);
    me.fn(me.ctx, m, e, &vm, NULL, scratch);
    worst = fmax(worst, fabs((vp - vm) / (2 * h) - jrow[k]));
    mj_deleteData(e);
  }
  CT_CHECK(worst < 1e-6);
  mj_deleteData(d);
}

// same transition as the direct calls, whatever the kind
static void test_dispatch(void) {
  ct_con con;
  ctu_transition a, b;
  double xs[] = {-0.03, -0.005, 0.0, 0.004, 0.01, 0.025, 0.3};
  int i, j, side;
  ctu_eq_rule rule;

  memset(&con, 0, sizeof(con));
  con.kind = CT_CON_INEQ;
  con.ineq = ctu_default_ineq_def();
  con.eq = ctu_default_eq_def();
  for (i = 0; i < 7; i++)
    for (j = 0; j < 7; j++) {
      ct_con_eval(&con, xs[i], xs[j], &a);
      ctu_ineq_eval(&con.ineq, xs[i], xs[j], &b);
      CT_CHECK(a.f == b.f && a.goal == b.goal && a.dx == b.dx && a.violated == b.violated);
    }
  con.kind = CT_CON_EQ;
  con.eq.target = 0.01;
  con.eq.band = 0.008;
  con.eq.thickness = 0.004;
  for (i = 0; i < 7; i++)
    for (j = 0; j < 7; j++) {
      ct_con_eval(&con, xs[i], xs[j], &a);
      ctu_eq_eval(&con.eq, xs[i], xs[j], &b, &side, &rule);
      CT_CHECK(a.f == b.f && a.goal == b.goal && a.dx == b.dx && a.violated == b.violated);
    }
}

static void test_violated(void) {
  ct_con con;
  memset(&con, 0, sizeof(con));

  // floor: x >= 0 within 10 um
  con.kind = CT_CON_INEQ;
  con.ineq = ctu_default_ineq_def();
  CT_CHECK(ct_con_violated(&con, -2e-5));
  CT_CHECK(!ct_con_violated(&con, -5e-6));
  CT_CHECK(!ct_con_violated(&con, 1.0));
  CT_CHECK(ct_con_violated(&con, NAN));

  // ceiling: x <= 0.5
  con.ineq.ti = 0.5;
  con.ineq.side = -1;
  CT_CHECK(ct_con_violated(&con, 0.50002));
  CT_CHECK(!ct_con_violated(&con, 0.499));
  CT_CHECK(!ct_con_violated(&con, -3.0));

  // band 0.3 +- 0.01
  con.kind = CT_CON_EQ;
  con.eq = ctu_default_eq_def();
  con.eq.target = 0.3;
  con.eq.band = 0.01;
  CT_CHECK(ct_con_violated(&con, 0.28));
  CT_CHECK(ct_con_violated(&con, 0.32));
  CT_CHECK(!ct_con_violated(&con, 0.305));
  CT_CHECK(!ct_con_violated(&con, 0.29));
  CT_CHECK(ct_con_violated(&con, INFINITY));
}

int main(void) {
  char err[1000] = "";
  mjModel* m = ct_model_from_string(CT_MODEL_LEG, err, sizeof(err));
  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return ct_test_finish("test_constraint");
  }
  test_measure(m);
  test_body_dir(m);
  test_dispatch();
  test_violated();
  mj_deleteModel(m);
  return ct_test_finish("test_constraint");
}
