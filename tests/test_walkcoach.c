// test_walkcoach.c: a pose source turned into the COACH of a walker (ct_walkcoach.h): the
// calibration puts the lowest of the eight foot points exactly on the floor at the lowest
// instant of the cycle, the coach's qpos is the walker's mapping of the pose at that pelvis
// height, and bad inputs fail with their status and a message.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/kin/ct_model.h"
#include "ct/walk/ct_walkcoach.h"
#include "ct_test.h"

#define PI 3.14159265358979323846

// a standing pose whose pelvis bobs by amp * cos(2 pi t / period): lowest at t = period / 2
typedef struct {
  double amp, period;
  double fail_after;   // s; the source fails beyond it (INFINITY: never)
} bob_src;

static ct_status bob_pose(const void* src, double t, ct_gait_pose* pose) {
  const bob_src* b = (const bob_src*)src;
  memset(pose, 0, sizeof(*pose));
  if (t > b->fail_after) return CT_ERR_RANGE;
  pose->pelvis_pos[0] = 1.2 * t;
  pose->pelvis_pos[2] = b->amp * cos(2 * PI * t / b->period);
  pose->hip_flex[0] = 0.2 * sin(2 * PI * t / b->period);
  pose->knee_flex[1] = 0.1;
  return CT_OK;
}

// the lowest of the four sites of both feet of qpos q
static double lowest_site(const mjModel* m, mjData* d, const ct_walker_map* map) {
  double z = INFINITY;
  mj_kinematics(m, d);
  for (int side = 0; side < 2; side++)
    for (int k = 0; k < 4; k++) z = fmin(z, d->site_xpos[3 * map->site[side][k] + 2]);
  return z;
}

static void test_calibration(const mjModel* m) {
  char err[512];
  bob_src b = {0.03, 1.0, INFINITY};
  ct_walker_map map;
  mjData* d = mj_makeData(m);
  double pz = 0, pz_floor = 0, lowest = INFINITY;
  ct_gait_pose pose;
  CT_CHECK(ct_walker_map_init(&map, m, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_walkcoach_calibrate(m, bob_pose, &b, b.period, 200, 0.0, &pz, err, sizeof(err)) ==
           CT_OK);
  // at that height the lowest point over the cycle's samples is on the floor, at t = 1/2
  for (int i = 0; i < 200; i++) {
    bob_pose(&b, b.period * i / 200, &pose);
    ct_walker_pose_qpos(&map, m, &pose, pz, d->qpos);
    lowest = fmin(lowest, lowest_site(m, d, &map));
  }
  CT_CHECK_NEAR(lowest, 0.0, 1e-12);
  bob_pose(&b, 0.5, &pose);
  ct_walker_pose_qpos(&map, m, &pose, pz, d->qpos);
  CT_CHECK_NEAR(lowest_site(m, d, &map), 0.0, 1e-12);
  // a raised floor raises the pelvis by as much
  CT_CHECK(ct_walkcoach_calibrate(m, bob_pose, &b, b.period, 200, 0.1, &pz_floor, err,
                                  sizeof(err)) == CT_OK);
  CT_CHECK_NEAR(pz_floor - pz, 0.1, 1e-12);
  // a deeper bob, a higher pelvis: the same pose at its lowest
  {
    bob_src b2 = {0.05, 1.0, INFINITY};
    double pz2 = 0;
    CT_CHECK(ct_walkcoach_calibrate(m, bob_pose, &b2, b2.period, 200, 0.0, &pz2, err,
                                    sizeof(err)) == CT_OK);
    CT_CHECK_NEAR(pz2 - pz, 0.02, 1e-12);
  }
  mj_deleteData(d);
}

static void test_coach(const mjModel* m) {
  char err[512];
  bob_src b = {0.03, 1.0, 0.8};
  ct_walkcoach wc;
  ct_walker_map map;
  ct_gait_pose pose;
  mjtNum q[64], q2[64];
  CT_CHECK(m->nq <= 64);
  CT_CHECK(ct_walker_map_init(&map, m, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_walkcoach_init(&wc, m, bob_pose, &b, 0.9, "bob", err, sizeof(err)) == CT_OK);
  CT_CHECK(!strcmp(wc.coach.name, "bob") && wc.coach.model == m && isinf(wc.coach.duration));
  // the coach's qpos at t is the walker's mapping of the source's pose at t
  CT_CHECK(ct_coach_sample(&wc.coach, 0.25, q) == CT_OK);
  bob_pose(&b, 0.25, &pose);
  ct_walker_pose_qpos(&map, m, &pose, 0.9, q2);
  CT_CHECK(memcmp(q, q2, sizeof(mjtNum) * (size_t)m->nq) == 0);
  CT_CHECK_NEAR(q[map.root_qadr + 2], 0.9 + 0.03 * cos(0.5 * PI), 1e-15);
  CT_CHECK_NEAR(q[map.hip_flex_qadr[0]], 0.2, 1e-15);
  CT_CHECK(q[map.leg_qadr[1][CT_LEG_KNEE]] == 0.1);
  // a source that fails makes the coach fail with its status
  CT_CHECK(ct_coach_sample(&wc.coach, 0.9, q) == CT_ERR_RANGE);
}

static void test_errors(const mjModel* m) {
  char err[512] = "";
  bob_src b = {0.03, 1.0, 0.5};
  ct_walkcoach wc;
  double pz = 0;
  mjModel* bare;
  CT_CHECK(ct_walkcoach_calibrate(m, bob_pose, &b, 0.0, 200, 0.0, &pz, err, sizeof(err)) ==
           CT_ERR_ARG);
  CT_CHECK(ct_walkcoach_calibrate(m, bob_pose, &b, 1.0, 1, 0.0, &pz, err, sizeof(err)) ==
           CT_ERR_ARG);
  // the source fails past half the cycle: the calibration says so
  CT_CHECK(ct_walkcoach_calibrate(m, bob_pose, &b, 1.0, 200, 0.0, &pz, err, sizeof(err)) ==
           CT_ERR_RANGE);
  CT_CHECK(strstr(err, "coach calibration") != NULL);
  CT_CHECK(ct_walkcoach_init(&wc, m, NULL, &b, 0.9, "bob", err, sizeof(err)) == CT_ERR_ARG);
  // a model without the walker's names
  bare = ct_model_from_string(
      "<mujoco><worldbody><geom name='floor' type='plane' size='1 1 0.1'/>"
      "<body name='pelvis'><freejoint name='root'/><geom type='sphere' size='0.1'/></body>"
      "</worldbody></mujoco>",
      err, sizeof(err));
  CT_CHECK(bare != NULL);
  if (bare) {
    CT_CHECK(ct_walkcoach_init(&wc, bare, bob_pose, &b, 0.9, "bob", err, sizeof(err)) ==
             CT_ERR_MODEL);
    CT_CHECK(strstr(err, "r_hip_flex") != NULL);
    CT_CHECK(ct_walkcoach_calibrate(bare, bob_pose, &b, 1.0, 200, 0.0, &pz, err, sizeof(err)) ==
             CT_ERR_MODEL);
    mj_deleteModel(bare);
  }
}

int main(void) {
  char err[1024];
  ct_walker_def wd = ct_default_walker_def();
  mjModel* m = ct_walker_load(&wd, err, sizeof(err));
  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return ct_test_finish("test_walkcoach");
  }
  test_calibration(m);
  test_coach(m);
  test_errors(m);
  mj_deleteModel(m);
  return ct_test_finish("test_walkcoach");
}
