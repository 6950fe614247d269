// test_correct.c: one Coach-Trainee correction step of a chain (ct_correct.h) on the planar
// 3-link leg above a floor (tests/ct_test_models.h).
#include <math.h>
#include <string.h>

#include "ct/correct/ct_correct.h"
#include "ct/kin/ct_model.h"
#include "ct_test.h"
#include "ct_test_models.h"

// trainee and coach leg poses (rad): knee bent, foot sole flat (hip + knee + ankle = 0)
#define TP_HIP 0.5
#define TP_KNEE -1.0
#define TP_ANKLE 0.5
#define CP_HIP 0.55
#define CP_KNEE -1.1
#define CP_ANKLE 0.55
// bound on the second-order height error of one step of size s: C2 s^2 (C2 in 1/m)
#define C2 10.0

typedef struct fixture_ {
  mjModel* m;
  mjData *coach, *trainee;
  ct_chain leg;            // hip, knee, ankle (dofs 6, 7, 8)
  int heel, toe;           // site ids
  ct_site_axis heel_z, toe_z;
  ct_con floor_heel, floor_toe;
  ct_correct_ws ws;
  ct_correct_def def;
} fixture;

// leg pose with the root at the origin's vertical, then the root moved so that site `site`
// is at height h (a vertical translation of the root moves every point one to one)
static void pose(fixture* fx, mjData* d, double hip, double knee, double ankle, int site,
                 double h) {
  memset(d->qpos, 0, sizeof(mjtNum) * (size_t)fx->m->nq);
  d->qpos[2] = 1.0;
  d->qpos[3] = 1.0;
  d->qpos[7] = hip;
  d->qpos[8] = knee;
  d->qpos[9] = ankle;
  ct_kin_forward(fx->m, d);
  d->qpos[2] += h - d->site_xpos[3 * site + 2];
  ct_kin_forward(fx->m, d);
}

// height of a site after integrating qvel from the trainee's configuration
static double height_after(fixture* fx, const mjtNum* qvel, int site) {
  mjData* d = mj_makeData(fx->m);
  double h;
  memcpy(d->qpos, fx->trainee->qpos, sizeof(mjtNum) * (size_t)fx->m->nq);
  ct_qpos_integrate(fx->m, d->qpos, qvel);
  ct_kin_forward(fx->m, d);
  h = d->site_xpos[3 * site + 2];
  mj_deleteData(d);
  return h;
}

static int fixture_init(fixture* fx) {
  char err[1000] = "";
  const char* names[] = {"ankle", "knee", "hip"};
  memset(fx, 0, sizeof(*fx));
  fx->m = ct_model_from_string(CT_MODEL_LEG, err, sizeof(err));
  if (!fx->m) {
    fprintf(stderr, "%s\n", err);
    return 0;
  }
  fx->coach = mj_makeData(fx->m);
  fx->trainee = mj_makeData(fx->m);
  if (ct_chain_from_joints(&fx->leg, fx->m, names, 3, err, sizeof(err)) != CT_OK) return 0;
  fx->heel = mj_name2id(fx->m, mjOBJ_SITE, "heel");
  fx->toe = mj_name2id(fx->m, mjOBJ_SITE, "toe");
  fx->heel_z.site = fx->heel;
  fx->heel_z.axis = 2;
  fx->toe_z.site = fx->toe;
  fx->toe_z.axis = 2;
  // floor at 0 with the default 2 cm transition zone
  memset(&fx->floor_heel, 0, sizeof(fx->floor_heel));
  fx->floor_heel.kind = CT_CON_INEQ;
  fx->floor_heel.ineq = ctu_default_ineq_def();
  fx->floor_heel.eq = ctu_default_eq_def();
  fx->floor_toe = fx->floor_heel;
  fx->floor_heel.measure = ct_measure_site_axis(&fx->heel_z);
  fx->floor_toe.measure = ct_measure_site_axis(&fx->toe_z);
  fx->def = ct_default_correct_def();
  return ct_correct_ws_init(&fx->ws, fx->m->nv) == CT_OK;
}

static void fixture_free(fixture* fx) {
  ct_correct_ws_free(&fx->ws);
  ct_correct_ws_free(&fx->ws);  // twice is safe
  if (fx->trainee) mj_deleteData(fx->trainee);
  if (fx->coach) mj_deleteData(fx->coach);
  if (fx->m) mj_deleteModel(fx->m);
}

// f = 1 with a reachable goal: the constraint holds to first order; the height error left
// after integrating is second order in the correction
static void test_first_order(fixture* fx) {
  const double devs[] = {0.02, 0.01, 0.005};
  double errs[3];
  mjtNum qvel[16];
  ct_correct_diag diag;
  int i, k;

  for (i = 0; i < 3; i++) {
    // coach under the floor (goal = TI = 0), trainee below it by devs[i]
    pose(fx, fx->coach, CP_HIP, CP_KNEE, CP_ANKLE, fx->heel, -0.03);
    pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, -devs[i]);
    memset(qvel, 0, sizeof(qvel));
    CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                              &fx->floor_heel, 1, NULL, qvel, &diag) == CT_OK);
    CT_CHECK(diag.nrows == 1);
    CT_CHECK(diag.tr[0].f == 1.0 && diag.f[0] == 1.0);
    CT_CHECK_NEAR(diag.tr[0].goal, 0.0, 1e-15);
    CT_CHECK_NEAR(diag.xt[0], -devs[i], 1e-12);
    CT_CHECK_NEAR(diag.xc[0], -0.03, 1e-12);
    CT_CHECK(diag.pinv.rank == 1);
    // only the chain moves
    for (k = 0; k < 6; k++) CT_CHECK(qvel[k] == 0.0);
    errs[i] = fabs(height_after(fx, qvel, fx->heel));
  }
  printf("test_correct: height error after the step: %.3g, %.3g, %.3g (deviation 2, 1, 0.5 cm)\n",
         errs[0], errs[1], errs[2]);
  for (i = 0; i < 3; i++) CT_CHECK(errs[i] < C2 * devs[i] * devs[i]);
  CT_CHECK(errs[0] / errs[1] > 3.0 && errs[0] / errs[1] < 5.0);
  CT_CHECK(errs[1] / errs[2] > 3.0 && errs[1] / errs[2] < 5.0);

  // a secondary task on the chain does not spoil the main task (to first order)
  pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, -0.01);
  memset(qvel, 0, sizeof(qvel));
  qvel[6] = 0.02;
  qvel[7] = -0.03;
  qvel[8] = 0.01;
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                            &fx->floor_heel, 1, NULL, qvel, NULL) == CT_OK);
  CT_CHECK(fabs(height_after(fx, qvel, fx->heel)) < C2 * 0.01 * 0.01 * 4);
}

// f = 0 (trainee far above its zone): the chain copies dz exactly, whatever the coach does
static void test_direct(fixture* fx) {
  mjtNum qvel[16], dz[16];
  ct_correct_diag diag;
  int k;
  pose(fx, fx->coach, CP_HIP, CP_KNEE, CP_ANKLE, fx->heel, -0.05);
  pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, 0.3);
  for (k = 0; k < fx->m->nv; k++) dz[k] = qvel[k] = 0.01 * (k + 1) * (k % 2 ? -1 : 1);
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                            &fx->floor_heel, 1, NULL, qvel, &diag) == CT_OK);
  CT_CHECK(diag.tr[0].f == 0.0 && diag.f[0] == 0.0);
  for (k = 0; k < fx->m->nv; k++) CT_CHECK(qvel[k] == dz[k]);

  // the same with both foot points
  {
    const ct_con rows[2] = {fx->floor_heel, fx->floor_toe};
    for (k = 0; k < fx->m->nv; k++) qvel[k] = dz[k];
    CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows,
                              2, NULL, qvel, &diag) == CT_OK);
    CT_CHECK(diag.f[0] == 0.0 && diag.f[1] == 0.0);
    for (k = 0; k < fx->m->nv; k++) CT_CHECK(qvel[k] == dz[k]);
  }
}

// the root follows the coach downwards (and pitches) by dz: the corrected foot still ends
// at TI, since the chain compensates the root's motion (error second order in the step)
static void test_root_motion(fixture* fx) {
  const double downs[] = {0.02, 0.01};
  double errs[2], h_free;
  mjtNum qvel[16];
  ct_correct_diag diag;
  int i, k;
  pose(fx, fx->coach, CP_HIP, CP_KNEE, CP_ANKLE, fx->heel, -0.01);
  pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, 0.0);   // on the floor: f = 1

  for (i = 0; i < 2; i++) {
    // uncorrected, the heel would go under the floor by the root's motion
    memset(qvel, 0, sizeof(qvel));
    qvel[2] = -downs[i];
    h_free = height_after(fx, qvel, fx->heel);
    CT_CHECK_NEAR(h_free, -downs[i], 1e-12);
    CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                              &fx->floor_heel, 1, NULL, qvel, &diag) == CT_OK);
    CT_CHECK(diag.f[0] == 1.0);
    CT_CHECK_NEAR(diag.tr[0].dx, 0.0, 1e-12);
    CT_CHECK_NEAR(diag.dx_eff[0], downs[i], 1e-12);   // J_root_z = 1
    CT_CHECK(qvel[2] == -downs[i]);                    // the root keeps its dz
    errs[i] = fabs(height_after(fx, qvel, fx->heel));
    CT_CHECK(errs[i] < C2 * downs[i] * downs[i]);
  }
  printf("test_correct: root down 2, 1 cm: heel error %.3g, %.3g m (uncorrected 2, 1 cm)\n",
         errs[0], errs[1]);
  CT_CHECK(errs[0] / errs[1] > 3.0 && errs[0] / errs[1] < 5.0);

  // root down and pitching (rotation about the pelvis y axis), at two scales: the error left
  // is second order (it includes products of the root's rotation and the chain's motion)
  for (i = 0; i < 2; i++) {
    double sc = i ? 0.5 : 1.0;
    memset(qvel, 0, sizeof(qvel));
    qvel[2] = -0.01 * sc;
    qvel[4] = 0.05 * sc;
    h_free = height_after(fx, qvel, fx->heel);
    CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                              &fx->floor_heel, 1, NULL, qvel, &diag) == CT_OK);
    for (k = 0; k < 6; k++)
      CT_CHECK(qvel[k] == (k == 2 ? -0.01 * sc : (k == 4 ? 0.05 * sc : 0.0)));
    errs[i] = fabs(height_after(fx, qvel, fx->heel));
    printf("test_correct: root down %g cm, pitching %g rad: heel error %.3g m (uncorrected %.3g)\n",
           sc, 0.05 * sc, errs[i], h_free);
    CT_CHECK(errs[i] < 0.1 * fabs(h_free));
  }
  CT_CHECK(errs[0] / errs[1] > 3.0 && errs[0] / errs[1] < 5.0);

  // both foot points on the floor, the root going down: both stay on the floor
  {
    ct_con rows[2];
    rows[0] = fx->floor_heel;
    rows[1] = fx->floor_toe;
    CT_CHECK_NEAR(fx->trainee->site_xpos[3 * fx->toe + 2], 0.0, 1e-12);   // flat foot
    memset(qvel, 0, sizeof(qvel));
    qvel[2] = -0.01;
    CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows,
                              2, NULL, qvel, &diag) == CT_OK);
    CT_CHECK(diag.f[0] == 1.0 && diag.f[1] == 1.0);
    CT_CHECK(diag.pinv.rank == 2);
    errs[0] = fabs(height_after(fx, qvel, fx->heel));
    errs[1] = fabs(height_after(fx, qvel, fx->toe));
    printf("test_correct: two rows, root down 1 cm: heel, toe error %.3g, %.3g m\n", errs[0],
           errs[1]);
    CT_CHECK(errs[0] < C2 * 0.01 * 0.01 && errs[1] < C2 * 0.01 * 0.01);
  }
}

// f_override replaces the computed f of its row; a negative entry keeps it
static void test_override(fixture* fx) {
  mjtNum qvel[16];
  ct_correct_diag diag;
  double f0 = 0.0, fneg = -1.0;
  int k;
  pose(fx, fx->coach, CP_HIP, CP_KNEE, CP_ANKLE, fx->heel, -0.01);
  pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, -0.01);
  memset(qvel, 0, sizeof(qvel));
  qvel[2] = -0.01;
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                            &fx->floor_heel, 1, &f0, qvel, &diag) == CT_OK);
  CT_CHECK(diag.tr[0].f == 1.0 && diag.f[0] == 0.0);
  for (k = 0; k < fx->m->nv; k++) CT_CHECK(qvel[k] == (k == 2 ? -0.01 : 0.0));
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg,
                            &fx->floor_heel, 1, &fneg, qvel, &diag) == CT_OK);
  CT_CHECK(diag.f[0] == 1.0);
  CT_CHECK(fabs(height_after(fx, qvel, fx->heel)) < C2 * 0.02 * 0.02);
}

// an equality row (strict, band 0): the heel is brought to the target height
static void test_equality(fixture* fx) {
  ct_con row = fx->floor_heel;
  mjtNum qvel[16];
  ct_correct_diag diag;
  row.kind = CT_CON_EQ;
  row.eq = ctu_default_eq_def();
  row.eq.target = 0.1;
  pose(fx, fx->coach, CP_HIP, CP_KNEE, CP_ANKLE, fx->heel, 0.2);
  pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, 0.11);
  memset(qvel, 0, sizeof(qvel));
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, &row, 1,
                            NULL, qvel, &diag) == CT_OK);
  CT_CHECK(diag.f[0] == 1.0);
  CT_CHECK_NEAR(diag.tr[0].dx, -0.01, 1e-12);
  CT_CHECK_NEAR(height_after(fx, qvel, fx->heel), 0.1, C2 * 0.01 * 0.01);
}

// the free root joins the chain (body path from the world): the correction is shared by the
// root and the leg, and the constraint still holds to first order
static void test_root_in_chain(fixture* fx) {
  ct_chain whole;
  char err[200];
  mjtNum qvel[16];
  ct_correct_diag diag;
  int foot = mj_name2id(fx->m, mjOBJ_BODY, "foot");
  CT_CHECK(ct_chain_from_bodies(&whole, fx->m, 0, foot, err, sizeof(err)) == CT_OK);
  CT_CHECK(whole.ndof == 9);
  pose(fx, fx->coach, CP_HIP, CP_KNEE, CP_ANKLE, fx->heel, -0.03);
  pose(fx, fx->trainee, TP_HIP, TP_KNEE, TP_ANKLE, fx->heel, -0.01);
  memset(qvel, 0, sizeof(qvel));
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &whole,
                            &fx->floor_heel, 1, NULL, qvel, &diag) == CT_OK);
  CT_CHECK(diag.f[0] == 1.0 && diag.dx_eff[0] == diag.tr[0].dx);
  CT_CHECK(qvel[2] > 0.0);   // the root's vertical translation takes part (J = 1)
  CT_CHECK(fabs(height_after(fx, qvel, fx->heel)) < C2 * 0.01 * 0.01);
}

// a measure plugged in by the caller, here one that fails (non-finite value)
static void nan_fn(const void* ctx, const mjModel* m, const mjData* d, double* value,
                   mjtNum* jac_full, mjtNum* scratch) {
  int k;
  (void)ctx;
  (void)d;
  (void)scratch;
  *value = NAN;
  if (jac_full)
    for (k = 0; k < m->nv; k++) jac_full[k] = 0.0;
}

// a non-finite row is CT_ERR_NUMERIC and the chain keeps dz
static void test_numeric(fixture* fx) {
  ct_con row = fx->floor_heel;
  mjtNum qvel[16];
  int k;
  row.measure.fn = nan_fn;
  row.measure.ctx = NULL;
  for (k = 0; k < fx->m->nv; k++) qvel[k] = 0.01 * k;
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, &row, 1,
                            NULL, qvel, NULL) == CT_ERR_NUMERIC);
  for (k = 0; k < fx->m->nv; k++) CT_CHECK(qvel[k] == 0.01 * k);
}

// argument and size errors leave qvel alone
static void test_errors(fixture* fx) {
  ct_con rows[CT_CORRECT_MAX_ROWS + 1];
  mjtNum qvel[16];
  ct_correct_ws small;
  int k;
  for (k = 0; k <= CT_CORRECT_MAX_ROWS; k++) rows[k] = fx->floor_heel;
  memset(qvel, 0, sizeof(qvel));
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows,
                            CT_CORRECT_MAX_ROWS + 1, NULL, qvel, NULL) == CT_ERR_SIZE);
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows,
                            -1, NULL, qvel, NULL) == CT_ERR_ARG);
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows, 1,
                            NULL, NULL, NULL) == CT_ERR_ARG);
  CT_CHECK(ct_correct_ws_init(&small, fx->m->nv - 1) == CT_OK);
  CT_CHECK(ct_correct_chain(&small, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows, 1,
                            NULL, qvel, NULL) == CT_ERR_SIZE);
  ct_correct_ws_free(&small);
  for (k = 0; k < fx->m->nv; k++) CT_CHECK(qvel[k] == 0.0);
  // no rows: nothing to do
  qvel[7] = 0.5;
  CT_CHECK(ct_correct_chain(&fx->ws, &fx->def, fx->m, fx->coach, fx->trainee, &fx->leg, rows, 0,
                            NULL, qvel, NULL) == CT_OK);
  CT_CHECK(qvel[7] == 0.5);
}

int main(void) {
  fixture fx;
  if (!fixture_init(&fx)) {
    CT_CHECK(0);
    fixture_free(&fx);
    return ct_test_finish("test_correct");
  }
  CT_CHECK(fx.m->nv == 9 && fx.leg.ndof == 3 && fx.leg.dof[0] == 6);
  test_first_order(&fx);
  test_direct(&fx);
  test_root_motion(&fx);
  test_override(&fx);
  test_equality(&fx);
  test_root_in_chain(&fx);
  test_numeric(&fx);
  test_errors(&fx);
  fixture_free(&fx);
  return ct_test_finish("test_correct");
}
