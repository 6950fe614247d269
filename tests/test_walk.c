// test_walk.c: the walking case study on short runs (about one gait cycle): the floor
// constraint holds on the four points, the automaton switches in the documented order around
// the coach's gait events, frames fall exactly on k / fps, and runs are deterministic; the
// readings of the paper (goal_time, strict_switch, leave_inverse) and the separating mode each
// give a property the other reading does not, and the verification of the goal removes the hop
// of a held foot (2 s runs).
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/motion/ct_boulic.h"
#include "ct/walk/ct_walk.h"
#include "ct/walk/ct_walkcoach.h"
#include "ct/exp/ct_walkexp.h"
#include "ct/walk/ct_walkmetrics.h"
#include "ct_test.h"

typedef struct {
  mjModel *m, *nominal;
  ct_boulic boulic;
  ct_walkcoach wc;
  ct_walk w;
} fixture;

// a caricatured walker (longer legs: the coach goes through the floor) on the Boulic coach,
// corrected with the definition def
static int setup_def(fixture* fx, const ct_walk_def* def, double leg_scale, double speed) {
  char err[1024];
  ct_walker_def wd = ct_default_walker_def(), nom = ct_default_walker_def();
  ct_boulic_def bd = ct_default_boulic_def();
  double pelvis_z;
  memset(fx, 0, sizeof(*fx));
  wd.leg_scale = leg_scale;
  bd.speed = speed;
  fx->m = ct_walker_load(&wd, err, sizeof(err));
  fx->nominal = ct_walker_load(&nom, err, sizeof(err));
  if (!fx->m || !fx->nominal || ct_boulic_init(&fx->boulic, &bd, err, sizeof(err)) != CT_OK ||
      ct_walkcoach_calibrate(fx->nominal, ct_boulic_pose_fn, &fx->boulic, fx->boulic.dc, 200, 0.0,
                             &pelvis_z, err, sizeof(err)) != CT_OK ||
      ct_walkcoach_init(&fx->wc, fx->m, ct_boulic_pose_fn, &fx->boulic, pelvis_z, "boulic", err,
                        sizeof(err)) != CT_OK ||
      ct_walk_init(&fx->w, def, fx->m, &fx->wc.coach, err, sizeof(err)) != CT_OK) {
    fprintf(stderr, "setup failed: %s\n", err);
    return 0;
  }
  return 1;
}

// the same with the default definition in mode
static int setup(fixture* fx, ct_walk_mode mode, double leg_scale, double speed) {
  ct_walk_def def = ct_default_walk_def();
  def.mode = mode;
  return setup_def(fx, &def, leg_scale, speed);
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

// a step trace for a run of `duration` s at 100 fps (ct_walk_attach_trace's bound)
static int trace_alloc(ct_walk_trace* tr, double duration, double dt_min) {
  memset(tr, 0, sizeof(*tr));
  tr->cap = (int)ceil(duration / dt_min) + 2 * (int)ceil(100 * duration) + 1;
  tr->t = malloc(sizeof(double) * (size_t)tr->cap);
  tr->z = malloc(sizeof(double) * 4 * (size_t)tr->cap);
  return tr->t && tr->z;
}

static void trace_free(ct_walk_trace* tr) {
  free(tr->t);
  free(tr->z);
}

// the trainee's lowest point over every accepted step of a trace (both feet)
static double trace_lowest(const ct_walk_trace* tr) {
  double z = INFINITY;
  for (int i = 0; i < tr->n; i++)
    for (int side = 0; side < 2; side++) z = fmin(z, tr->z[4 * i + 2 * CT_BODY_TRAINEE + side]);
  return z;
}

// the constraint holds on the four points in every corrected mode, while the coach penetrates,
// under both readings of the goal's time (ct_goal_time), at every frame and at every accepted
// internal step (the step trace).
// step_end: no step is left unresolved, every state within tol of the floor.
// step_start (the default): a DIRECT leg that reached the floor before its still-descending
// coach is released by the coach at the step's start (the goal is the coach's height at t,
// above the floor) while dz takes it down with the coach's increment: the step ends below
// the floor whatever its length, so shortening cannot resolve it and it is accepted at dt_min
// (unresolved; 7 such steps per 4 s in mode dissymmetric, each less than 0.1 mm below the
// tolerance: -0.159 mm at worst over 4 s, -0.136 mm over the 1.1 s here, with 1 unresolved
// step). That is a property of the reading, not a failure of the verification: the check is
// that these excursions stay bounded (every accepted state within 2 tol = tol + 0.1 mm of the
// floor) and few. The frames alone do not see them (0.000 mm at every frame).
static void test_constraint_holds(void) {
  const ct_walk_mode modes[3] = {CT_WALK_NONE, CT_WALK_SYMMETRIC, CT_WALK_DISSYMMETRIC};
  const ct_goal_time readings[2] = {CT_GOAL_STEP_END, CT_GOAL_STEP_START};
  const char* const reading_names[2] = {"step_end", "step_start"};
  for (int g = 0; g < 2; g++)
    for (int i = 0; i < 3; i++) {
      fixture fx;
      ct_walk_trace tr;
      ct_walk_def def = ct_default_walk_def();
      double worst = 0, coach_worst = 0, step_worst;
      def.mode = modes[i];
      def.goal_time = readings[g];
      if (!setup_def(&fx, &def, 1.05, 1.4)) {
        CT_CHECK(0);
        continue;
      }
      if (!trace_alloc(&tr, 1.1, def.dt_min)) {
        CT_CHECK(0);
        trace_free(&tr);
        teardown(&fx);
        continue;
      }
      ct_walk_attach_trace(&fx.w, &tr);
      for (int k = 0; k <= 110; k++) {
        if (k > 0) CT_CHECK(ct_walk_advance(&fx.w, k / 100.0) == CT_OK);
        for (int side = 0; side < 2; side++) {
          worst = fmin(worst, lowest(&fx.w, fx.w.trainee_d, side));
          coach_worst = fmin(coach_worst, lowest(&fx.w, fx.w.coach_d, side));
        }
      }
      step_worst = trace_lowest(&tr);
      printf("mode %s, goal_time %s: lowest trainee point %.3f mm at the frames, %.4f mm over "
             "the %d accepted steps, coach %.1f mm; %ld unresolved steps\n",
             ct_walk_mode_names[modes[i]], reading_names[g], 1e3 * worst, 1e3 * step_worst, tr.n,
             1e3 * coach_worst, fx.w.diag.unresolved);
      CT_CHECK(!tr.truncated);
      CT_CHECK(coach_worst < -0.02);  // the caricature creates centimetres of penetration
      if (readings[g] == CT_GOAL_STEP_END) {
        CT_CHECK(worst >= -fx.w.def.tol - 1e-9);
        CT_CHECK(step_worst >= -fx.w.def.tol - 1e-9);
        CT_CHECK(fx.w.diag.unresolved == 0);
      } else {
        CT_CHECK(worst >= -2 * fx.w.def.tol);
        CT_CHECK(step_worst >= -2 * fx.w.def.tol);
        CT_CHECK(fx.w.diag.unresolved <= 3);   // measured 1 (dissymmetric), 0 (none, symmetric)
      }
      trace_free(&tr);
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

// ---------------------------------------------------------------- readings of the paper

// metrics of a 2 s walk experiment (legs x1.05, 1.4 m/s, 100 fps) with mode and readings;
// the caller deletes the object (NULL on failure)
static cJSON* readings_run(ct_walk_mode mode, ct_goal_time goal, ct_strict_switch strict,
                           ct_leave_inverse leave) {
  ct_walkexp_def def = ct_default_walkexp_def();
  cJSON *m = NULL, *d = NULL;
  char err[1024];
  def.duration = 2.0;
  def.walker.leg_scale = 1.05;
  def.boulic.speed = 1.4;
  def.walk.mode = mode;
  def.walk.goal_time = goal;
  def.walk.strict = strict;
  def.walk.leave_inverse = leave;
  if (ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) != CT_OK) {
    fprintf(stderr, "walk experiment failed: %s\n", err);
    cJSON_Delete(m);
    m = NULL;
  }
  cJSON_Delete(d);
  return m;
}

static double key(const cJSON* m, const char* name) {
  const cJSON* x = m ? cJSON_GetObjectItemCaseSensitive(m, name) : NULL;
  return cJSON_IsNumber(x) ? x->valuedouble : NAN;
}

// goal_time (mode symmetric): under step_start the coach's motion over a step reaches the
// trainee only through dz, weighted by 1 - f, so near the floor (f -> 1) it trails its
// descending coach by about one step (docs/transition.md: e' = (1 - f) e - f h dx_c/dt): a
// mattress, touchdown_slowdown_ratio 0.878 over 4 s, 0.874 over these 2 s. Under step_end the
// coach's increment is also in the nominal task and f dx + (1 - f) J dz is the coach's own
// motion: no mattress, 0.984 over 4 s, 0.985 over 2 s.
static void test_goal_time(void) {
  cJSON* start = readings_run(CT_WALK_SYMMETRIC, CT_GOAL_STEP_START, CT_STRICT_COACH,
                              CT_LEAVE_F_ZERO);
  cJSON* end = readings_run(CT_WALK_SYMMETRIC, CT_GOAL_STEP_END, CT_STRICT_COACH, CT_LEAVE_F_ZERO);
  double s_start = key(start, "touchdown_slowdown_ratio");
  double s_end = key(end, "touchdown_slowdown_ratio");
  printf("goal_time (symmetric, 2 s): touchdown_slowdown_ratio step_start %.3f (%g events), "
         "step_end %.3f (%g events)\n", s_start, key(start, "slowdown_events"), s_end,
         key(end, "slowdown_events"));
  CT_CHECK(start && end);
  CT_CHECK(key(start, "slowdown_events") >= 3 && key(end, "slowdown_events") >= 3);
  CT_CHECK(s_start < s_end - 0.05);
  CT_CHECK(s_start < 0.95);
  CT_CHECK(s_end > 0.95);
  cJSON_Delete(start);
  cJSON_Delete(end);
}

// strict_switch (mode none, the zero-thickness zone): the limit of the transition function
// releases a trainee as soon as it is above TI + tol, so it falls back into the floor with the
// coach and the verification shortens step after step (hundreds); the coach-held switch keeps
// it on the floor while the coach is under it (tens of shortenings) and lets it go later
// (liftoff_delay_crossing_ms 3.4 vs -21.4 ms over 2 s)
static void test_strict_switch(void) {
  cJSON* coach = readings_run(CT_WALK_NONE, CT_GOAL_STEP_START, CT_STRICT_COACH, CT_LEAVE_F_ZERO);
  cJSON* limit = readings_run(CT_WALK_NONE, CT_GOAL_STEP_START, CT_STRICT_LIMIT, CT_LEAVE_F_ZERO);
  double sh_coach = key(coach, "step_shortenings"), sh_limit = key(limit, "step_shortenings");
  double d_coach = key(coach, "liftoff_delay_crossing_ms");
  double d_limit = key(limit, "liftoff_delay_crossing_ms");
  printf("strict_switch (none, 2 s): coach %g shortenings, lift-off delay %.2f ms; limit %g "
         "shortenings, lift-off delay %.2f ms\n", sh_coach, d_coach, sh_limit, d_limit);
  CT_CHECK(coach && limit);
  CT_CHECK(sh_limit >= 100);                 // chatter: hundreds
  CT_CHECK(sh_coach < 100);                  // tens
  CT_CHECK(sh_limit > 5 * sh_coach);
  CT_CHECK(key(coach, "liftoff_crossing_events") >= 3);
  CT_CHECK(key(limit, "liftoff_crossing_events") >= 3);
  CT_CHECK(d_coach > d_limit + 10);          // the coach holds
  cJSON_Delete(coach);
  cJSON_Delete(limit);
}

// leave_inverse (mode dissymmetric): f_zero leaves INVERSE only once the trainee has left the
// zone (f = 0: its lowest point at or above TD = TI + thickness), one INVERSE -> DIRECT per
// toe-off or swing scuff; f_below_one leaves it as soon as the zone's f drops below 1, which
// happens on the floor in the stance: the leg switches back to DIRECT (where the strict switch
// gives f = 1 again) and forth, step after step, so it leaves INVERSE with its foot on the
// floor and many times per stance. Transitions are counted from the diagnostics per frame and
// the foot's height read at the end of the frame in which they happened.
static void test_leave_inverse(void) {
  const ct_leave_inverse readings[2] = {CT_LEAVE_F_ZERO, CT_LEAVE_F_BELOW_ONE};
  long n_id[2] = {0, 0};
  int on_floor[2] = {0, 0}, in_zone[2] = {0, 0};
  double first_id[2] = {-1, -1};
  for (int r = 0; r < 2; r++) {
    fixture fx;
    ct_walk_def def = ct_default_walk_def();
    long prev[2] = {0, 0};
    def.mode = CT_WALK_DISSYMMETRIC;
    def.leave_inverse = readings[r];
    if (!setup_def(&fx, &def, 1.05, 1.4)) {
      CT_CHECK(0);
      continue;
    }
    for (int k = 1; k <= 200; k++) {
      CT_CHECK(ct_walk_advance(&fx.w, k / 100.0) == CT_OK);
      for (int side = 0; side < 2; side++) {
        long c = fx.w.diag.transitions[side][1];
        double z = lowest(&fx.w, fx.w.trainee_d, side);
        if (c == prev[side]) continue;
        n_id[r] += c - prev[side];
        prev[side] = c;
        if (first_id[r] < 0) first_id[r] = k / 100.0;
        if (z < def.floor_z + 1e-3) on_floor[r]++;
        if (z < def.floor_z + def.thickness - 1e-6) in_zone[r]++;
      }
    }
    teardown(&fx);
  }
  printf("leave_inverse (dissymmetric, 2 s): f_zero %ld INVERSE->DIRECT (%d frames with one in "
         "the zone, first at %.2f s), f_below_one %ld (%d frames with one on the floor, first at "
         "%.2f s)\n", n_id[0], in_zone[0], first_id[0], n_id[1], on_floor[1], first_id[1]);
  CT_CHECK(in_zone[0] == 0);          // f_zero: every I->D above the zone
  CT_CHECK(n_id[0] >= 4 && n_id[0] <= 10);   // measured 7: one per toe-off or scuff
  CT_CHECK(on_floor[1] >= 10);        // f_below_one: I->D with the foot on the floor
  CT_CHECK(n_id[1] > 10 * n_id[0]);   // measured 140 against 7
  CT_CHECK(first_id[1] < first_id[0]);
}

// mode separating (beyond the paper): the four points on or above floor - tol at every frame
// and every accepted step, no shortened step, and a lift-off ahead of the coach's floor
// crossing (it rises with the coach under the floor as soon as the coach's rise outruns the
// gap: liftoff_delay_crossing_ms -25.7 over 4 s, -25.0 over 2 s)
static void test_separating(void) {
  cJSON* m = readings_run(CT_WALK_SEPARATING, CT_GOAL_STEP_START, CT_STRICT_COACH, CT_LEAVE_F_ZERO);
  fixture fx;
  ct_walk_trace tr;
  double step_worst = -INFINITY;
  long shortenings = -1;
  printf("separating (2 s): four points %.4f mm below the floor at worst, %g shortenings, %g "
         "unresolved, lift-off delay %.2f ms over %g lift-offs\n",
         key(m, "points_penetration_max_mm"), key(m, "step_shortenings"),
         key(m, "unresolved_steps"), key(m, "liftoff_delay_crossing_ms"),
         key(m, "liftoff_crossing_events"));
  CT_CHECK(m != NULL);
  CT_CHECK(key(m, "points_penetration_max_mm") <= 1e3 * ct_default_walk_def().tol + 1e-9);
  CT_CHECK(key(m, "step_shortenings") == 0);
  CT_CHECK(key(m, "unresolved_steps") == 0);
  CT_CHECK(key(m, "liftoff_crossing_events") >= 3);
  CT_CHECK(key(m, "liftoff_delay_crossing_ms") < 0);
  cJSON_Delete(m);
  // every accepted step, on the step trace
  if (setup(&fx, CT_WALK_SEPARATING, 1.05, 1.4)) {
    if (trace_alloc(&tr, 2.0, fx.w.def.dt_min)) {
      ct_walk_attach_trace(&fx.w, &tr);
      for (int k = 1; k <= 200; k++) CT_CHECK(ct_walk_advance(&fx.w, k / 100.0) == CT_OK);
      step_worst = trace_lowest(&tr);
      shortenings = fx.w.diag.shortenings;
      CT_CHECK(!tr.truncated);
    }
    trace_free(&tr);
    teardown(&fx);
  }
  printf("separating (2 s): lowest trainee point %.4f mm over every accepted step, %ld "
         "shortenings\n", 1e3 * step_worst, shortenings);
  CT_CHECK(step_worst >= ct_default_walk_def().floor_z - ct_default_walk_def().tol - 1e-9);
  CT_CHECK(shortenings == 0);
}

// verify (step 5): at the paper's step (one 40 ms step a frame at 25 fps) the first-order step
// lifts a held foot tens of mm above its goal and the paper's verification (violation) accepts
// it; verifying the goal too shortens those steps until the held point ends within tol (plus
// what dt_min leaves) of its goal
static void test_verify(void) {
  ct_walkexp_def def = ct_default_walkexp_def();
  const ct_walk_verify v[2] = {CT_VERIFY_VIOLATION, CT_VERIFY_GOAL};
  double hop[2], shorter[2];
  def.duration = 2.0;
  def.fps = 25;
  def.walker.leg_scale = 1.05;
  def.boulic.speed = 1.4;
  def.walk.dt_max = 0.04;
  for (int i = 0; i < 2; i++) {
    cJSON *m = NULL, *d = NULL;
    char err[1024];
    def.walk.verify = v[i];
    if (ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) != CT_OK)
      fprintf(stderr, "walk experiment failed: %s\n", err);
    hop[i] = key(m, "hold_hop_max_mm");
    shorter[i] = key(m, "step_shortenings");
    CT_CHECK(key(m, "points_penetration_max_mm") <= 0.5);
    cJSON_Delete(m);
    cJSON_Delete(d);
  }
  printf("verify (dissymmetric, 25 fps, 40 ms steps, 2 s): hop %.2f mm with violation, %.3f mm "
         "with goal; shortened steps %g and %g\n", hop[0], hop[1], shorter[0], shorter[1]);
  CT_CHECK(hop[0] > 10);
  CT_CHECK(hop[1] < 1);
  CT_CHECK(shorter[1] > shorter[0]);
}

// the default step bound keeps the hop of a held foot under 1 mm at output rates of 24 to
// 120 fps, with the paper's verification (issue 20: 0.46 mm at 1.4 m/s; 1.86 mm with the 10 ms
// bound it had before); at 0.9 m/s the heel of a flat foot, made the driving point with its
// coach 11.8 mm up, is pulled to that goal: not a hop (it read 6.4 mm before the hop counted
// only points held at their goal)
static void test_default_hop(void) {
  const double rates[4] = {24, 60, 120, 60}, speeds[4] = {1.4, 1.4, 1.4, 0.9};
  double worst = 0;
  for (int i = 0; i < 4; i++) {
    ct_walkexp_def def = ct_default_walkexp_def();
    cJSON *m = NULL, *d = NULL;
    char err[1024];
    def.duration = 2.0;
    def.fps = rates[i];
    def.walker.leg_scale = 1.05;
    def.boulic.speed = speeds[i];
    def.walk.thickness = 0.02;
    def.walk.mode = CT_WALK_DISSYMMETRIC;
    if (ct_walkexp_run(&def, NULL, 1, NULL, NULL, &m, &d, err, sizeof(err)) != CT_OK)
      fprintf(stderr, "walk experiment failed: %s\n", err);
    worst = fmax(worst, key(m, "hold_hop_max_mm"));
    cJSON_Delete(m);
    cJSON_Delete(d);
  }
  printf("default step bound: the largest hop at 24, 60 and 120 fps (1.4 m/s) and 60 fps "
         "(0.9 m/s) is %.3f mm\n", worst);
  CT_CHECK(worst > 0 && worst < 1.0);
  CT_CHECK(ct_default_walk_def().verify == CT_VERIFY_VIOLATION);   // the paper's reading kept
}

int main(void) {
  test_default_hop();
  test_constraint_holds();
  test_corner_points();
  test_frame_sync();
  test_automaton_order();
  test_coach_and_loop();
  test_deterministic();
  test_goal_time();
  test_strict_switch();
  test_leave_inverse();
  test_separating();
  test_verify();
  return ct_test_finish("test_walk");
}
