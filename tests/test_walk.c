// test_walk.c: the walking case study on short runs (about one gait cycle): the floor
// constraint holds on the four points, the automaton switches in the documented order around
// the coach's gait events, frames fall exactly on k / fps, and runs are deterministic.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/ct_boulic.h"
#include "ct/ct_walk.h"
#include "ct/ct_walkcoach.h"
#include "ct/ct_walkexp.h"
#include "ct/ct_walkmetrics.h"
#include "ct_test.h"

typedef struct {
  mjModel *m, *nominal;
  ct_boulic boulic;
  ct_walkcoach wc;
  ct_walk w;
} fixture;

// a caricatured walker (longer legs: the coach goes through the floor) on the Boulic coach
static int setup(fixture* fx, ct_walk_mode mode, double leg_scale, double speed) {
  char err[1024];
  ct_walker_def wd = ct_default_walker_def(), nom = ct_default_walker_def();
  ct_boulic_def bd = ct_default_boulic_def();
  ct_walk_def def = ct_default_walk_def();
  double pelvis_z;
  memset(fx, 0, sizeof(*fx));
  wd.leg_scale = leg_scale;
  bd.speed = speed;
  def.mode = mode;
  fx->m = ct_walker_load(&wd, err, sizeof(err));
  fx->nominal = ct_walker_load(&nom, err, sizeof(err));
  if (!fx->m || !fx->nominal || ct_boulic_init(&fx->boulic, &bd, err, sizeof(err)) != CT_OK ||
      ct_walkcoach_calibrate(fx->nominal, ct_boulic_pose_fn, &fx->boulic, fx->boulic.dc, 200, 0.0,
                             &pelvis_z, err, sizeof(err)) != CT_OK ||
      ct_walkcoach_init(&fx->wc, fx->m, ct_boulic_pose_fn, &fx->boulic, pelvis_z, "boulic", err,
                        sizeof(err)) != CT_OK ||
      ct_walk_init(&fx->w, &def, fx->m, &fx->wc.coach, err, sizeof(err)) != CT_OK) {
    fprintf(stderr, "setup failed: %s\n", err);
    return 0;
  }
  return 1;
}

static void teardown(fixture* fx) {
  ct_walk_free(&fx->w);
  if (fx->m) mj_deleteModel(fx->m);
  if (fx->nominal) mj_deleteModel(fx->nominal);
}

static double lowest(const ct_walk* w, const mjData* d, int side) {
  double z = INFINITY;
  for (int k = 0; k < 4; k++) z = fmin(z, d->site_xpos[3 * w->map.site[side][k] + 2]);
  return z;
}

// the constraint holds on the four points in every corrected mode, while the coach penetrates
static void test_constraint_holds(void) {
  const ct_walk_mode modes[3] = {CT_WALK_NONE, CT_WALK_SYMMETRIC, CT_WALK_DISSYMMETRIC};
  for (int i = 0; i < 3; i++) {
    fixture fx;
    double worst = 0, coach_worst = 0;
    if (!setup(&fx, modes[i], 1.05, 1.4)) {
      CT_CHECK(0);
      continue;
    }
    for (int k = 0; k <= 110; k++) {
      if (k > 0) CT_CHECK(ct_walk_advance(&fx.w, k / 100.0) == CT_OK);
      for (int side = 0; side < 2; side++) {
        worst = fmin(worst, lowest(&fx.w, fx.w.trainee_d, side));
        coach_worst = fmin(coach_worst, lowest(&fx.w, fx.w.coach_d, side));
      }
    }
    printf("mode %s: lowest trainee point %.3f mm, coach %.1f mm\n", ct_walk_mode_names[modes[i]],
           1e3 * worst, 1e3 * coach_worst);
    CT_CHECK(worst >= -fx.w.def.tol - 1e-9);
    CT_CHECK(coach_worst < -0.02);  // the caricature creates centimetres of penetration
    CT_CHECK(fx.w.diag.unresolved == 0);
    teardown(&fx);
  }
}

// the corner candidates (the vertices of the sole boxes) keep MuJoCo's geometry itself out of
// the floor, where the paper's four midline points let the edge of a rolled foot dig in
static void test_corner_points(void) {
  const ct_walk_points sets[2] = {CT_POINTS_PAPER, CT_POINTS_CORNERS};
  double depth[2] = {0, 0};
  for (int i = 0; i < 2; i++) {
    ct_walkexp_def def = ct_default_walkexp_def();
    cJSON *m = NULL, *d = NULL;
    char err[1024];
    def.duration = 2.0;
    def.walker.leg_scale = 1.05;
    def.walk.points = sets[i];
    CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) == CT_OK);
    if (m) depth[i] = cJSON_GetObjectItem(m, "penetration_max_mm")->valuedouble;
    cJSON_Delete(m);
    cJSON_Delete(d);
  }
  printf("geometry penetration: paper points %.2f mm, corner points %.2f mm\n", depth[0],
         depth[1]);
  CT_CHECK(depth[1] < 0.5);
  CT_CHECK(depth[0] > 1.0);
}

// output frames land exactly on k / fps whatever steps were taken in between
static void test_frame_sync(void) {
  fixture fx;
  int exact = 1;
  if (!setup(&fx, CT_WALK_DISSYMMETRIC, 1.05, 1.4)) {
    CT_CHECK(0);
    return;
  }
  for (int k = 1; k <= 110; k++) {
    double tk = (double)k / 100.0;
    CT_CHECK(ct_walk_advance(&fx.w, tk) == CT_OK);
    if (fx.w.t != tk) exact = 0;
  }
  CT_CHECK(exact);
  CT_CHECK(fx.w.diag.steps > 110);        // more internal steps than frames ...
  CT_CHECK(fx.w.diag.shortenings > 0);    // ... because some were shortened and redone
  teardown(&fx);
}

// the automaton, per leg: DIRECT -> INVERSE only when the trainee's lowest point has reached
// the floor (strict switch; seen at the end of the frame, so still inside the zone),
// INVERSE -> DIRECT only once it has left the transition zone (f = 0 means xt >= TD),
// alternating, with a D -> I at every coach heel strike
static void test_automaton_order(void) {
  fixture fx;
  double hs[2], to[2];
  int prev[2];
  int n_di[2] = {0, 0}, n_id[2] = {0, 0}, order_ok = 1, contact_ok = 1, zone_ok = 1;
  int strike_seen[2][4] = {{0}};
  if (!setup(&fx, CT_WALK_DISSYMMETRIC, 1.05, 1.4)) {
    CT_CHECK(0);
    return;
  }
  ct_boulic_events(&fx.boulic, hs, to);
  for (int s = 0; s < 2; s++) prev[s] = fx.w.leg[s].state;
  for (int k = 1; k <= 250; k++) {
    double t = k / 100.0;
    CT_CHECK(ct_walk_advance(&fx.w, t) == CT_OK);
    for (int s = 0; s < 2; s++) {
      int st = fx.w.leg[s].state;
      double z = lowest(&fx.w, fx.w.trainee_d, s);
      double cyc = t / fx.boulic.dc - hs[s];           // cycles since this leg's first strike
      double ph = cyc - floor(cyc);
      if (st == prev[s]) continue;
      if (st == CT_LEG_INVERSE) {
        n_di[s]++;
        if (n_di[s] > n_id[s] + 1) order_ok = 0;
        if (z > fx.w.def.floor_z + fx.w.def.thickness) {  // reached the floor, still in the zone
          contact_ok = 0;
          printf("D->I at t=%.2f leg %d with lowest point at %.4f m\n", t, s, z);
        }
        if (ph < 0.15 && cyc >= 0 && (int)cyc < 4) strike_seen[s][(int)cyc] = 1;
      } else {
        n_id[s]++;
        if (n_id[s] > n_di[s] + 1) order_ok = 0;
        if (z < fx.w.def.floor_z + fx.w.def.thickness - 1e-6) zone_ok = 0;
      }
      prev[s] = st;
    }
  }
  printf("automaton: right %d D->I, %d I->D; left %d D->I, %d I->D\n", n_di[0], n_id[0], n_di[1],
         n_id[1]);
  CT_CHECK(order_ok);
  CT_CHECK(contact_ok);
  CT_CHECK(zone_ok);
  // 2.5 s at 1.4 m/s (cycle 1.05 s): strikes of the right leg in cycles 1 and 2, of the left
  // leg (first strike at half a cycle) in cycles 0 and 1
  CT_CHECK(strike_seen[0][1] && strike_seen[0][2]);
  CT_CHECK(strike_seen[1][0] && strike_seen[1][1]);
  teardown(&fx);
}

// the coach mode is the coach; the loop mode corrects each frame on its own
static void test_coach_and_loop(void) {
  fixture fx;
  if (setup(&fx, CT_WALK_COACH, 1.05, 1.4)) {
    double gap = 0;
    for (int k = 1; k <= 50; k++) {
      CT_CHECK(ct_walk_advance(&fx.w, k / 100.0) == CT_OK);
      for (int i = 0; i < fx.m->nq; i++)
        gap = fmax(gap, fabs(fx.w.trainee_d->qpos[i] - fx.w.coach_d->qpos[i]));
    }
    CT_CHECK(gap == 0);
  } else {
    CT_CHECK(0);
  }
  teardown(&fx);
  if (setup(&fx, CT_WALK_LOOP, 1.05, 1.4)) {
    double worst = 0;
    for (int k = 1; k <= 110; k++) {
      CT_CHECK(ct_walk_advance(&fx.w, k / 100.0) == CT_OK);
      for (int side = 0; side < 2; side++) worst = fmin(worst, lowest(&fx.w, fx.w.trainee_d, side));
    }
    printf("loop: lowest point %.3f mm, %ld iterations over 110 frames, %ld not converged\n",
           1e3 * worst, fx.w.diag.loop_iterations, fx.w.diag.loop_nonconverged);
    CT_CHECK(worst >= -1e-3 || fx.w.diag.loop_nonconverged > 0);
    CT_CHECK(fx.w.diag.loop_iterations > 110);
  } else {
    CT_CHECK(0);
  }
  teardown(&fx);
}

// the same config gives the same metrics (the timing keys excepted)
static void test_deterministic(void) {
  ct_walkexp_def def = ct_default_walkexp_def();
  cJSON *m1 = NULL, *d1 = NULL, *m2 = NULL, *d2 = NULL;
  char err[1024];
  def.duration = 1.2;
  def.walker.leg_scale = 1.05;
  CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m1, &d1, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m2, &d2, err, sizeof(err)) == CT_OK);
  if (m1 && m2) {
    char *s1, *s2;
    cJSON_DeleteItemFromObject(m1, "us_per_frame");
    cJSON_DeleteItemFromObject(m2, "us_per_frame");
    cJSON_DeleteItemFromObject(m1, "frame_cost_vs_kinematics");
    cJSON_DeleteItemFromObject(m2, "frame_cost_vs_kinematics");
    s1 = cJSON_Print(m1);
    s2 = cJSON_Print(m2);
    CT_CHECK(s1 && s2 && strcmp(s1, s2) == 0);
    CT_CHECK(cJSON_GetObjectItem(m1, "frames")->valuedouble == 120);
    CT_CHECK(cJSON_GetObjectItem(d1, "mujoco_warnings")->valuedouble == 0);
    cJSON_free(s1);
    cJSON_free(s2);
  }
  cJSON_Delete(m1);
  cJSON_Delete(d1);
  cJSON_Delete(m2);
  cJSON_Delete(d2);
}

int main(void) {
  test_constraint_holds();
  test_corner_points();
  test_frame_sync();
  test_automaton_order();
  test_coach_and_loop();
  test_deterministic();
  return ct_test_finish("test_walk");
}
