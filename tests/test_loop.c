// test_loop.c: the Fig. 1a baseline correction loop (ct_loop.h) on the planar 3-link leg.
#include <math.h>
#include <string.h>

#include "ct/correct/ct_loop.h"
#include "ct/kin/ct_model.h"
#include "ct_test.h"
#include "ct_test_models.h"

// leg pose (rad) with the root moved so that site `site` is at height h (m)
static void pose(const mjModel* m, mjData* d, double hip, double knee, double ankle, int site,
                 double h) {
  memset(d->qpos, 0, sizeof(mjtNum) * (size_t)m->nq);
  d->qpos[2] = 1.0;
  d->qpos[3] = 1.0;
  d->qpos[7] = hip;
  d->qpos[8] = knee;
  d->qpos[9] = ankle;
  ct_kin_forward(m, d);
  d->qpos[2] += h - d->site_xpos[3 * site + 2];
  ct_kin_forward(m, d);
}

int main(void) {
  char err[1000] = "";
  const char* names[] = {"hip", "knee", "ankle"};
  mjModel* m = ct_model_from_string(CT_MODEL_LEG, err, sizeof(err));
  mjData* d;
  mjtNum qpos_coach[16];
  ct_chain leg;
  ct_site_axis heel_z;
  ct_con row;
  ct_loop_ws ws;
  ct_loop_def def = ct_default_loop_def();
  ct_loop_result res, res2;
  ct_status st;
  const double devs[] = {0.05, 0.1};
  int iters[2], i, k;

  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return ct_test_finish("test_loop");
  }
  d = mj_makeData(m);
  CT_CHECK(ct_chain_from_joints(&leg, m, names, 3, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_loop_ws_init(&ws, m->nv) == CT_OK);
  heel_z.site = mj_name2id(m, mjOBJ_SITE, "heel");
  heel_z.axis = 2;
  memset(&row, 0, sizeof(row));
  row.kind = CT_CON_INEQ;
  row.ineq = ctu_default_ineq_def();
  row.eq = ctu_default_eq_def();
  row.measure = ct_measure_site_axis(&heel_z);

  // defaults as documented
  CT_CHECK(def.max_iter == 200 && def.max_step == 0.005 && def.gain == 0.1);

  // reachable: the coach's heel under the floor by 5 and 10 cm; iterations ~ deviation/max_step
  for (i = 0; i < 2; i++) {
    pose(m, d, 0.5, -1.0, 0.5, heel_z.site, -devs[i]);
    memcpy(qpos_coach, d->qpos, sizeof(mjtNum) * (size_t)m->nq);
    st = ct_loop_correct(&ws, &def, m, d, qpos_coach, &leg, &row, 1, &res);
    CT_CHECK(st == CT_OK);
    CT_CHECK(res.converged == 1);
    CT_CHECK(res.kinematics_evals == res.iterations + 1);
    CT_CHECK(res.violation <= row.ineq.tol);
    CT_CHECK(d->site_xpos[3 * heel_z.site + 2] >= -row.ineq.tol);
    // the root (outside the chain) did not move
    for (k = 0; k < 7; k++) CT_CHECK(d->qpos[k] == qpos_coach[k]);
    iters[i] = res.iterations;
    printf("test_loop: deviation %g m, max_step %g m: %d iterations, %d kinematics, heel %.3g m\n",
           devs[i], def.max_step, res.iterations, res.kinematics_evals,
           d->site_xpos[3 * heel_z.site + 2]);
    CT_CHECK(res.iterations >= (int)(devs[i] / def.max_step + 0.5));
    CT_CHECK(res.iterations <= (int)(devs[i] / def.max_step + 0.5) + 2);
  }
  CT_CHECK(iters[1] >= 2 * iters[0] - 2 && iters[1] <= 2 * iters[0] + 2);

  // already satisfied: no iteration, one kinematic evaluation
  pose(m, d, 0.5, -1.0, 0.5, heel_z.site, 0.2);
  memcpy(qpos_coach, d->qpos, sizeof(mjtNum) * (size_t)m->nq);
  CT_CHECK(ct_loop_correct(&ws, &def, m, d, qpos_coach, &leg, &row, 1, &res) == CT_OK);
  CT_CHECK(res.iterations == 0 && res.kinematics_evals == 1 && res.converged == 1);
  CT_CHECK(res.violation == 0.0);

  // unreachable: the heel below -0.5 m while the straight leg only reaches 0.05 m
  def.max_iter = 60;
  row.ineq.ti = -0.5;
  row.ineq.side = -1;
  pose(m, d, 0.5, -1.0, 0.5, heel_z.site, 0.3);
  memcpy(qpos_coach, d->qpos, sizeof(mjtNum) * (size_t)m->nq);
  st = ct_loop_correct(&ws, &def, m, d, qpos_coach, &leg, &row, 1, &res);
  CT_CHECK(st == CT_ERR_NOT_CONVERGED);
  CT_CHECK(res.converged == 0);
  CT_CHECK(res.iterations == def.max_iter);
  CT_CHECK(res.kinematics_evals == def.max_iter + 1);
  CT_CHECK(res.violation > 0.4);
  printf("test_loop: unreachable goal: %d iterations, violation %.3g m, heel %.3g m\n",
         res.iterations, res.violation, d->site_xpos[3 * heel_z.site + 2]);
  // a larger budget does not help
  def.max_iter = 120;
  pose(m, d, 0.5, -1.0, 0.5, heel_z.site, 0.3);
  CT_CHECK(ct_loop_correct(&ws, &def, m, d, qpos_coach, &leg, &row, 1, &res2) ==
           CT_ERR_NOT_CONVERGED);
  CT_CHECK(res2.violation > 0.4);

  // argument errors
  CT_CHECK(ct_loop_correct(&ws, &def, m, d, NULL, &leg, &row, 1, &res) == CT_ERR_ARG);
  CT_CHECK(ct_loop_correct(&ws, &def, m, d, qpos_coach, &leg, &row, CT_LOOP_MAX_ROWS + 1, &res) ==
           CT_ERR_SIZE);

  ct_loop_ws_free(&ws);
  ct_loop_ws_free(&ws);
  mj_deleteData(d);
  mj_deleteModel(m);
  return ct_test_finish("test_loop");
}
