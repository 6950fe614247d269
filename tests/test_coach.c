// test_coach.c: the coach interface (ct_coach.h): ct_coach_sample hands the coach, the time
// and qpos to the source's function and returns its status; a missing coach, function or
// qpos, and a time that is not >= 0 (negative, NaN) are CT_ERR_ARG without calling the source
// or touching qpos; t = 0 and any order of times (the step varies) are accepted.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/kin/ct_coach.h"
#include "ct/kin/ct_model.h"
#include "ct_test.h"
#include "ct_test_models.h"

// what the source saw
static int calls = 0;
static const ct_coach* seen_coach = NULL;
static double seen_t = -1;

typedef struct {
  double speed;  // qpos[0] = speed t, qpos[i] = i + t for the others
} toy_ctx;

static ct_status toy_sample(const ct_coach* c, double t, mjtNum* qpos) {
  const toy_ctx* ctx = (const toy_ctx*)c->ctx;
  calls++;
  seen_coach = c;
  seen_t = t;
  if (t > c->duration) return CT_ERR_RANGE;  // a finite source refuses a time beyond its end
  qpos[0] = ctx->speed * t;
  for (int i = 1; i < c->model->nq; i++) qpos[i] = i + t;
  return CT_OK;
}

static int untouched(const mjtNum* q, int n) {
  for (int i = 0; i < n; i++)
    if (q[i] != -7.0) return 0;
  return 1;
}

int main(void) {
  char err[512] = "";
  mjModel* m = ct_model_from_string(CT_MODEL_LEG, err, (int)sizeof(err));
  toy_ctx ctx = {1.5};
  ct_coach coach;
  mjtNum q[64];
  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return ct_test_finish("test_coach");
  }
  coach.name = "toy";
  coach.model = m;
  coach.sample = toy_sample;
  coach.ctx = &ctx;
  coach.duration = 2.0;

  // a valid call is forwarded: the same coach, the same t, qpos written by the source
  for (int i = 0; i < 64; i++) q[i] = -7.0;
  CT_CHECK(ct_coach_sample(&coach, 0.75, q) == CT_OK);
  CT_CHECK(calls == 1 && seen_coach == &coach && seen_t == 0.75);
  CT_CHECK_NEAR(q[0], 1.5 * 0.75, 0);
  CT_CHECK_NEAR(q[m->nq - 1], m->nq - 1 + 0.75, 0);
  CT_CHECK(q[m->nq] == -7.0);  // nothing beyond nq

  // t = 0 is a valid time; times in any order (the step varies, a shortened step goes back)
  {
    const double ts[5] = {0.0, 0.013, 1.9, 0.4, 0.0};
    for (int k = 0; k < 5; k++) {
      CT_CHECK(ct_coach_sample(&coach, ts[k], q) == CT_OK);
      CT_CHECK(seen_t == ts[k]);
      CT_CHECK_NEAR(q[0], 1.5 * ts[k], 0);
    }
    CT_CHECK(calls == 6);
  }

  // the source's own status comes back unchanged
  CT_CHECK(ct_coach_sample(&coach, 2.5, q) == CT_ERR_RANGE);
  CT_CHECK(calls == 7 && seen_t == 2.5);

  // the argument errors: no call, qpos untouched
  {
    ct_coach nofn = coach;
    const double bad_t[3] = {-1e-12, -1.0, NAN};
    nofn.sample = NULL;
    calls = 0;
    for (int i = 0; i < 64; i++) q[i] = -7.0;
    CT_CHECK(ct_coach_sample(NULL, 0.5, q) == CT_ERR_ARG);
    CT_CHECK(ct_coach_sample(&nofn, 0.5, q) == CT_ERR_ARG);
    CT_CHECK(ct_coach_sample(&coach, 0.5, NULL) == CT_ERR_ARG);
    for (int k = 0; k < 3; k++) CT_CHECK(ct_coach_sample(&coach, bad_t[k], q) == CT_ERR_ARG);
    CT_CHECK(calls == 0);
    CT_CHECK(untouched(q, 64));
  }

  // a periodic source (duration INFINITY) samples far in time like any other
  coach.duration = INFINITY;
  CT_CHECK(ct_coach_sample(&coach, 1e6, q) == CT_OK);
  CT_CHECK_NEAR(q[0], 1.5e6, 0);
  mj_deleteModel(m);
  return ct_test_finish("test_coach");
}
