// test_walkmetrics.c: ct_walk_metrics_compute on SYNTHETIC frames whose answers are known by
// construction (the artifact measures of the step trace: tests/test_artifacts.c), the cost
// entries (ct_walk_cost_compute), and the field list's table (ct_walk_metric_table).
//
// Frames of 100 fps. Ground contact: the trainee's geometry 2 mm deep in 10 frames, 6 mm in 5
// (the points above the floor: hidden), 10 mm above it otherwise; the coach's 30 mm deep
// throughout; the trainee's points 1 mm up (one 4 mm deep) sliding at 0.2 m/s, the coach's
// right foot 10 mm up sliding at 1 m/s; then the trainee lifted 49 mm (a floating clip).
// Fidelity: constant errors of 0.01 rad (right leg, f = 0) and 0.02 rad (left leg, f = 1), one
// joint ramping at 0.5 rad/s from frame 60.
// Events: a coach stance [50, 120) and the trainee's three frames later. A hip flexion that
// wraps at +-180 deg is no error and no velocity jump.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/walk/ct_walkmetrics.h"
#include "ct_test.h"

#define DT 0.01
#define DEG (180.0 / 3.14159265358979323846)

static ct_walk_frame frames[200];

// both bodies' four points of a foot at height z and horizontal x
static void set_foot(ct_walk_frame* fr, int body, int side, double z, double x) {
  for (int p = 0; p < 4; p++) {
    fr->pz[body][side][p] = z;
    fr->pxy[body][side][p][0] = x;
    fr->pxy[body][side][p][1] = 0.1 * side;
  }
}

static void contact_frames(int n) {
  memset(frames, 0, sizeof(frames));
  for (int k = 0; k < n; k++) {
    ct_walk_frame* fr = &frames[k];
    fr->t = k * DT;
    fr->geo[0][0] = k < 10 ? -0.002 : 0.01;
    fr->geo[0][1] = k >= 20 && k < 25 ? -0.006 : 0.02;
    fr->geo[1][0] = -0.03;
    fr->geo[1][1] = 0.04;
    for (int side = 0; side < 2; side++) {
      set_foot(fr, 0, side, k == 50 ? -0.004 : 0.001, 0.2 * k * DT);
      set_foot(fr, 1, side, side == 0 ? 0.01 : 0.1, 1.0 * k * DT);
    }
    for (int side = 0; side < 2; side++) {
      fr->f[side] = side == 0 ? 0.0 : 1.0;
      for (int j = 0; j < CT_LEG_NJOINT; j++) {
        double ramp = j == CT_LEG_HIP_FLEX && k >= 60 ? 0.5 * (k - 60) * DT : 0;
        fr->q[1][side][j] = 0.1 * j + ramp;
        fr->q[0][side][j] = fr->q[1][side][j] + (side == 0 ? 0.01 : 0.02);
      }
    }
    fr->limit_violations = k < 3 ? 1 : 0;
  }
}

static void test_contact_and_fidelity(void) {
  ct_metrics_def def = ct_default_metrics_def();
  ct_walk_metrics mt;
  contact_frames(100);
  ct_walk_metrics_compute(&def, frames, 100, DT, &mt);
  CT_CHECK(mt.frames == 100);
  CT_CHECK_NEAR(mt.penetration_max_mm, 6.0, 1e-9);
  CT_CHECK_NEAR(mt.penetration_mean_mm, 1e3 * (10 * 0.002 + 5 * 0.006) / 100, 1e-9);
  CT_CHECK_NEAR(mt.coach_penetration_max_mm, 30.0, 1e-9);
  CT_CHECK_NEAR(mt.coach_penetration_mean_mm, 30.0, 1e-9);
  CT_CHECK_NEAR(mt.points_penetration_max_mm, 4.0, 1e-9);
  CT_CHECK(mt.hidden_penetration_frames == 5);
  CT_CHECK_NEAR(mt.float_mean_mm, 1e3 * 85 * 0.01 / 100, 1e-9);
  CT_CHECK_NEAR(mt.coach_float_mean_mm, 0.0, 1e-12);
  // the trainee's points stay in contact and slide 2 mm a frame, below the skating speed; the
  // coach's right foot is below skate_height but above the contact height, at 1 m/s: the
  // coach never comes within 5 mm of the floor, so its skate band starts at its lowest
  // point (10 mm up) and its right foot's 10 mm a frame is skate (it read a silent 0)
  CT_CHECK_NEAR(mt.skate_mean_mm, 2.0, 1e-9);
  CT_CHECK_NEAR(mt.skating_ratio, 0.0, 1e-12);
  CT_CHECK_NEAR(mt.coach_skate_mean_mm, 10.0, 1e-9);
  CT_CHECK_NEAR(mt.coach_skating_ratio, 1.0, 1e-12);
  // one stance over the whole run: no lift-off, and no touchdown after the first frame
  CT_CHECK(mt.liftoff_events == 0 && mt.touchdown_events == 0);
  CT_CHECK(mt.liftoff_delay_ms == 0 && mt.touchdown_speed_ratio == 0);
  // fidelity of the 14 leg joints
  CT_CHECK_NEAR(mt.joint_rms_deg, sqrt((0.01 * 0.01 + 0.02 * 0.02) / 2) * DEG, 1e-9);
  CT_CHECK_NEAR(mt.joint_max_deg, 0.02 * DEG, 1e-9);
  CT_CHECK_NEAR(mt.joint_rms_direct_deg, 0.01 * DEG, 1e-9);
  CT_CHECK_NEAR(mt.joint_vel_jump_max_deg_s, 0.5 * DEG, 1e-6);
  CT_CHECK_NEAR(mt.direct_fraction, 0.5, 1e-12);
  CT_CHECK(mt.joint_limit_violations == 3);
  // the trainee lifted 49 mm (a floating clip: no point within 5 mm of the floor): its float
  // is reported, and its skate is the same 2 mm a frame as on the floor, not 0
  contact_frames(100);
  for (int k = 0; k < 100; k++)
    for (int side = 0; side < 2; side++) {
      frames[k].geo[0][side] += 0.049;
      for (int p = 0; p < 4; p++) frames[k].pz[0][side][p] = 0.050;  // 1 mm up, lifted
    }
  ct_walk_metrics_compute(&def, frames, 100, DT, &mt);
  CT_CHECK_NEAR(mt.float_mean_mm, 1e3 * (10 * 0.047 + 5 * 0.043 + 85 * 0.050) / 100, 1e-9);
  CT_CHECK_NEAR(mt.skate_mean_mm, 2.0, 1e-9);
  printf("floating 49 mm: float_mean_mm %.2f, skate_mean_mm %.3f\n", mt.float_mean_mm,
         mt.skate_mean_mm);
  // a wrap: the coach's hip flexion and the trainee's written on the other side of +-180 deg
  // from frame 40 (-178.8 then 175.2 deg, 6 deg a frame: the clip) is one pose, not
  // a 354 deg error or a 35,400 deg/s jump
  contact_frames(100);
  for (int k = 0; k < 100; k++)
    for (int b = 0; b < 2; b++) {  // the trainee 0.01 rad off, and wrapped back from frame 70
      double deg = k < 40 ? -178.8 : 175.2 - 360.0 * (b == 0 && k >= 70);
      frames[k].q[b][0][CT_LEG_HIP_FLEX] = deg / DEG + (b == 0 ? 0.01 : 0);
    }
  ct_walk_metrics_compute(&def, frames, 100, DT, &mt);
  CT_CHECK_NEAR(mt.joint_max_deg, 0.02 * DEG, 1e-9);
  CT_CHECK(mt.joint_vel_jump_max_deg_s < 6.01 / DT);  // the 6 deg step, not 354
  printf("a wrap: joint_max_deg %.3f, joint_vel_jump_max_deg_s %.1f\n", mt.joint_max_deg,
         mt.joint_vel_jump_max_deg_s);
  // fewer than two frames: nothing but the count
  ct_walk_metrics_compute(&def, frames, 1, DT, &mt);
  CT_CHECK(mt.frames == 1 && mt.penetration_max_mm == 0 && mt.joint_rms_deg == 0);
}

// the right foot's lowest point: the coach in stance over [50, 120) with a 3-frame lift at
// 80-82 (merged), the trainee over [53, 123) with a 3-frame touch at 160-162 (dropped); the
// left foot never down
static void event_frames(int n) {
  memset(frames, 0, sizeof(frames));
  for (int k = 0; k < n; k++) {
    ct_walk_frame* fr = &frames[k];
    int coach_down = k >= 50 && k < 120 && !(k >= 80 && k < 83);
    int trainee_down = (k >= 53 && k < 123) || (k >= 160 && k < 163);
    fr->t = k * DT;
    set_foot(fr, 1, 0, coach_down ? 0.0 : 0.05, 0);
    set_foot(fr, 0, 0, trainee_down ? 0.0 : 0.05, 0);
    set_foot(fr, 1, 1, 0.05, 0);
    set_foot(fr, 0, 1, 0.05, 0);
    for (int b = 0; b < 2; b++)
      for (int side = 0; side < 2; side++) fr->geo[b][side] = 0.05;
  }
}

static void test_events(void) {
  ct_metrics_def def = ct_default_metrics_def();
  ct_walk_metrics mt;
  event_frames(200);
  ct_walk_metrics_compute(&def, frames, 200, DT, &mt);
  // lift-offs at 123 and 120: 30 ms late, as abrupt as the coach's
  CT_CHECK(mt.liftoff_events == 1);
  CT_CHECK_NEAR(mt.liftoff_delay_ms, 30.0, 1e-9);
  CT_CHECK_NEAR(mt.liftoff_accel_ratio, 1.0, 1e-9);
  // touchdowns at 53 and 50, both at 5 m/s; the trainee lags from frame 50, 50 mm up
  CT_CHECK(mt.touchdown_events == 1);
  CT_CHECK_NEAR(mt.touchdown_speed_ratio, 1.0, 1e-9);
  CT_CHECK_NEAR(mt.touchdown_lag_mm, 50.0, 1e-9);
  // the matching span: 25 frames (0.25 s) late still matches, 26 does not
  for (int shift = 25; shift <= 26; shift++) {
    for (int k = 0; k < 200; k++) {
      int trainee_down = k >= 50 + shift && k < 120 + shift;
      set_foot(&frames[k], 0, 0, trainee_down ? 0.0 : 0.05, 0);
    }
    ct_walk_metrics_compute(&def, frames, 200, DT, &mt);
    CT_CHECK(mt.liftoff_events == (shift == 25) && mt.touchdown_events == (shift == 25));
    if (shift == 25) CT_CHECK_NEAR(mt.liftoff_delay_ms, 250.0, 1e-9);
  }
}

static void test_cost(void) {
  ct_walk_diag dg;
  ct_walk_cost c;
  memset(&dg, 0, sizeof(dg));
  dg.steps = 300;
  dg.shortenings = 7;
  dg.unresolved = 2;
  dg.kin_evals = 650;
  dg.loop_iterations = 50;
  dg.loop_nonconverged = 1;
  ct_walk_cost_compute(&dg, 100, 20.0, 4.0, &c);
  CT_CHECK(c.step_shortenings == 7 && c.unresolved_steps == 2);
  CT_CHECK(c.steps_per_frame == 3.0 && c.kin_evals_per_frame == 6.5);
  CT_CHECK(c.loop_iterations_per_frame == 0.5 && c.loop_nonconverged_frames == 1);
  CT_CHECK(c.us_per_frame == 20.0 && c.frame_cost_vs_kinematics == 5.0);
  ct_walk_cost_compute(&dg, 0, 20.0, 0.0, &c);   // no frames, no kinematics timing
  CT_CHECK(c.steps_per_frame == 300 && c.frame_cost_vs_kinematics == 0);
}

static void test_table(void) {
  static const char* const units[] = {"mm", "ms", "deg", "deg/s", "us", "ratio", "fraction",
                                      "count", "per frame", "BW", "N", "N m", "BW H", "BW/s",
                                      "N m/s", "deg/s^3", NULL};
  int ok_units = 1, unique = 1, labels = 1;
  CT_CHECK(CT_WALK_NMETRICS == 84);
  CT_CHECK(!strcmp(ct_walk_metric_table[0].key, "penetration_max_mm"));
  CT_CHECK(!strcmp(ct_walk_metric_table[CT_WALK_NMETRICS - 1].key, "frame_cost_vs_kinematics"));
  CT_CHECK(!strcmp(ct_walk_metric_table[27].key, "liftoff_crossing_events"));
  for (int i = 0; i < CT_WALK_NMETRICS; i++) {
    const ct_walk_metric_info* m = &ct_walk_metric_table[i];
    int known = 0;
    for (int u = 0; units[u]; u++) known |= !strcmp(m->unit, units[u]);
    ok_units &= known;
    labels &= m->label && m->label[0] != 0;
    for (int j = 0; j < i; j++) unique &= strcmp(m->key, ct_walk_metric_table[j].key) != 0;
  }
  CT_CHECK(ok_units && unique && labels);
}

int main(void) {
  test_contact_and_fidelity();
  test_events();
  test_cost();
  test_table();
  return ct_test_finish("test_walkmetrics");
}
