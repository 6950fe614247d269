// test_kin.c: chains, qpos difference/integration and site Jacobians (ct_kin.h).
#include <math.h>
#include <string.h>

#include "ct/kin/ct_kin.h"
#include "ct/kin/ct_model.h"
#include "ct_test.h"
#include "ct_test_models.h"

// deterministic pseudo-random numbers in [-1, 1]
static unsigned long rng_state_ = 12345u;
static double rnd(void) {
  rng_state_ = (rng_state_ * 1103515245u + 12345u) & 0x7fffffffu;
  return 2.0 * (double)rng_state_ / (double)0x7fffffff - 1.0;
}

// a random configuration: random positions and hinge angles, random unit quaternions
static void random_qpos(const mjModel* m, mjtNum* qpos) {
  int j, k;
  for (k = 0; k < m->nq; k++) qpos[k] = 0.5 * rnd();
  for (j = 0; j < m->njnt; j++) {
    int a = m->jnt_qposadr[j];
    if (m->jnt_type[j] == mjJNT_FREE) a += 3;
    if (m->jnt_type[j] == mjJNT_FREE || m->jnt_type[j] == mjJNT_BALL) {
      double n = 0;
      for (k = 0; k < 4; k++) {
        qpos[a + k] = rnd();
        n += qpos[a + k] * qpos[a + k];
      }
      for (k = 0; k < 4; k++) qpos[a + k] /= sqrt(n);
    }
  }
}

static void test_chain_names(const mjModel* m) {
  ct_chain c;
  char err[200] = "";
  const char* arm[] = {"elbow", "shoulder"};
  const char* mixed[] = {"side", "elbow"};
  const char* root[] = {"root"};
  const char* bad[] = {"shoulder", "elbw"};
  const char* twice[] = {"elbow", "elbow"};
  int k;

  // ball = 3 dofs, hinge = 1, sorted in tree order whatever the order of the names
  CT_CHECK(ct_chain_from_joints(&c, m, arm, 2, err, sizeof(err)) == CT_OK);
  CT_CHECK(c.ndof == 4);
  for (k = 0; k < 4 && k < c.ndof; k++) CT_CHECK(c.dof[k] == 6 + k);
  CT_CHECK(ct_chain_from_joints(&c, m, mixed, 2, err, sizeof(err)) == CT_OK);
  CT_CHECK(c.ndof == 2 && c.dof[0] == 9 && c.dof[1] == 11);
  CT_CHECK(ct_chain_has(&c, 11) && ct_chain_has(&c, 9) && !ct_chain_has(&c, 10));

  // free = 6 dofs
  CT_CHECK(ct_chain_from_joints(&c, m, root, 1, err, sizeof(err)) == CT_OK);
  CT_CHECK(c.ndof == 6);
  for (k = 0; k < 6 && k < c.ndof; k++) CT_CHECK(c.dof[k] == k);

  // an unknown name is an error that names it
  err[0] = 0;
  CT_CHECK(ct_chain_from_joints(&c, m, bad, 2, err, sizeof(err)) == CT_ERR_ARG);
  CT_CHECK(strstr(err, "elbw") != NULL);
  CT_CHECK(c.ndof == 0);
  err[0] = 0;
  CT_CHECK(ct_chain_from_joints(&c, m, twice, 2, err, sizeof(err)) == CT_ERR_ARG);
  CT_CHECK(strstr(err, "elbow") != NULL);
}

static void test_chain_bodies(const mjModel* m) {
  ct_chain c;
  char err[200] = "";
  int torso = mj_name2id(m, mjOBJ_BODY, "torso");
  int hand = mj_name2id(m, mjOBJ_BODY, "hand");
  int other = mj_name2id(m, mjOBJ_BODY, "other");
  int k;

  // from the world: the free root joins the chain (6 + 3 + 1 + 1 dofs)
  CT_CHECK(ct_chain_from_bodies(&c, m, 0, hand, err, sizeof(err)) == CT_OK);
  CT_CHECK(c.ndof == 11);
  for (k = 0; k < 11 && k < c.ndof; k++) CT_CHECK(c.dof[k] == k);
  CT_CHECK(!ct_chain_has(&c, 11));

  // from the torso: its own (root) joint is excluded
  CT_CHECK(ct_chain_from_bodies(&c, m, torso, hand, err, sizeof(err)) == CT_OK);
  CT_CHECK(c.ndof == 5);
  for (k = 0; k < 5 && k < c.ndof; k++) CT_CHECK(c.dof[k] == 6 + k);

  // a base that is not an ancestor of the tip
  err[0] = 0;
  CT_CHECK(ct_chain_from_bodies(&c, m, other, hand, err, sizeof(err)) == CT_ERR_ARG);
  CT_CHECK(strstr(err, "other") != NULL && strstr(err, "hand") != NULL);
  CT_CHECK(ct_chain_from_bodies(&c, m, 0, m->nbody, err, sizeof(err)) == CT_ERR_ARG);
}

// qpos difference and integration over unit time are inverse of each other, with
// quaternions kept unit
static void test_diff_integrate(const mjModel* m) {
  mjtNum q1[32], q2[32], q[32], dq[32], back[32];
  int k, trial, j;
  CT_CHECK(m->nq <= 32 && m->nv <= 32);
  for (trial = 0; trial < 5; trial++) {
    random_qpos(m, q1);
    random_qpos(m, q2);
    ct_qpos_diff(m, dq, q1, q2);
    memcpy(q, q1, sizeof(mjtNum) * (size_t)m->nq);
    ct_qpos_integrate(m, q, dq);
    // compare through a difference so that q and -q are the same rotation
    ct_qpos_diff(m, back, q, q2);
    for (k = 0; k < m->nv; k++) CT_CHECK_NEAR(back[k], 0.0, 1e-10);
    // quaternions component-wise, up to sign
    for (j = 0; j < m->njnt; j++) {
      int a = m->jnt_qposadr[j] + (m->jnt_type[j] == mjJNT_FREE ? 3 : 0);
      if (m->jnt_type[j] == mjJNT_FREE || m->jnt_type[j] == mjJNT_BALL) {
        double dot = 0, n = 0;
        for (k = 0; k < 4; k++) {
          dot += q[a + k] * q2[a + k];
          n += q[a + k] * q[a + k];
        }
        CT_CHECK_NEAR(fabs(dot), 1.0, 1e-10);
        CT_CHECK_NEAR(n, 1.0, 1e-12);
      }
    }
    // the free joint's position part is plain addition
    for (k = 0; k < 3; k++) CT_CHECK_NEAR(q[k], q2[k], 1e-12);
    // integrating a velocity and differencing gives it back
    for (k = 0; k < m->nv; k++) dq[k] = 0.3 * rnd();
    memcpy(q, q1, sizeof(mjtNum) * (size_t)m->nq);
    ct_qpos_integrate(m, q, dq);
    ct_qpos_diff(m, back, q1, q);
    for (k = 0; k < m->nv; k++) CT_CHECK_NEAR(back[k], dq[k], 1e-10);
  }
}

// site Jacobians against central finite differences, perturbing through ct_qpos_integrate
// so that free and ball dofs are handled in MuJoCo's own velocity convention
static void test_jac_fd(const mjModel* m) {
  mjData* d = mj_makeData(m);
  mjData* dp = mj_makeData(m);
  ct_chain all, arm;
  char err[200];
  const char* names[] = {"root", "shoulder", "elbow", "wrist", "side"};
  const char* arm_names[] = {"wrist", "shoulder"};
  int site = mj_name2id(m, mjOBJ_SITE, "tip");
  mjtNum jac[3 * 32], jarm[3 * 32], scratch[3 * 32], row[32], full[32], v[32];
  mjtNum pp[3], pm[3];
  const double h = 1e-6;
  double maxerr = 0;
  int k, r, trial, ax;

  CT_CHECK(ct_chain_from_joints(&all, m, names, 5, err, sizeof(err)) == CT_OK);
  CT_CHECK(all.ndof == m->nv);
  CT_CHECK(ct_chain_from_joints(&arm, m, arm_names, 2, err, sizeof(err)) == CT_OK);
  for (trial = 0; trial < 3; trial++) {
    random_qpos(m, d->qpos);
    ct_kin_forward(m, d);
    ct_site_jac(m, d, site, &all, jac, scratch);
    for (k = 0; k < m->nv; k++) {
      // p(q + h e_k) - p(q - h e_k)
      memset(v, 0, sizeof(v));
      v[k] = h;
      memcpy(dp->qpos, d->qpos, sizeof(mjtNum) * (size_t)m->nq);
      ct_qpos_integrate(m, dp->qpos, v);
      ct_kin_forward(m, dp);
      ct_site_pos(m, dp, site, pp);
      v[k] = -h;
      memcpy(dp->qpos, d->qpos, sizeof(mjtNum) * (size_t)m->nq);
      ct_qpos_integrate(m, dp->qpos, v);
      ct_kin_forward(m, dp);
      ct_site_pos(m, dp, site, pm);
      for (r = 0; r < 3; r++) {
        double e = fabs(jac[r * all.ndof + k] - (pp[r] - pm[r]) / (2 * h));
        if (e > maxerr) maxerr = e;
      }
    }
    // the free root's translation moves the site one to one; the side slide not at all
    for (r = 0; r < 3; r++)
      for (k = 0; k < 3; k++) CT_CHECK_NEAR(jac[r * all.ndof + k], r == k ? 1.0 : 0.0, 1e-12);
    for (r = 0; r < 3; r++) CT_CHECK(jac[r * all.ndof + 11] == 0.0);
    // a sub-chain selects the same columns; the axis rows agree with the full Jacobian
    ct_site_jac(m, d, site, &arm, jarm, scratch);
    for (r = 0; r < 3; r++)
      for (k = 0; k < arm.ndof; k++)
        CT_CHECK(jarm[r * arm.ndof + k] == jac[r * all.ndof + arm.dof[k]]);
    for (ax = 0; ax < 3; ax++) {
      ct_site_jac_axis(m, d, site, ax, &arm, row, full, scratch);
      for (k = 0; k < arm.ndof; k++) CT_CHECK(row[k] == jarm[ax * arm.ndof + k]);
      for (k = 0; k < m->nv; k++) CT_CHECK(full[k] == jac[ax * all.ndof + k]);
    }
  }
  printf("test_kin: max |J - J_fd| = %.3g (h = %g)\n", maxerr, h);
  CT_CHECK(maxerr < 1e-8);
  mj_deleteData(dp);
  mj_deleteData(d);
}

int main(void) {
  char err[1000] = "";
  mjModel* m = ct_model_from_string(CT_MODEL_TREE, err, sizeof(err));
  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return ct_test_finish("test_kin");
  }
  CT_CHECK(m->nq == 14 && m->nv == 12);
  test_chain_names(m);
  test_chain_bodies(m);
  test_diff_integrate(m);
  test_jac_fd(m);
  mj_deleteModel(m);
  return ct_test_finish("test_kin");
}
