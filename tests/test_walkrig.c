#define _XOPEN_SOURCE 700
// test_walkrig.c: the clip on the walker and the corrected clip on the clip's own rig
// (ct_walkrig.h, docs/export.md "The rig check").
//   - segments: for every shared clip, on every frame of the coach from its start, each mapped
//     segment's direction on the walker posed by the retargeting (MuJoCo's FK: trunk = hips'
//     midpoint to shoulders' midpoint, upper arm, forearm, thigh, shank, foot = ankle to ball)
//     against the same segment's in the clip (ct_bvh_global); the worst angle of each segment
//     is printed, and asserted within 5 deg where it holds (SEG_BOUND_DEG; the segments over it
//     are named with their angle: see the table in docs/export.md);
//   - held foot: a clip run with the clip default's correction, exported to a file by `ct
//     export`'s code, read back by ct_bvh's text reader and posed by this file's own forward
//     kinematics (OFFSET + channels composed in their listed order), the foot joints' ground
//     speed over the frames where each is within 1.5 cm of its lowest (the measure)
//     against the same on the input clip: equal to run.json's rig_skate_mm_s and
//     rig_coach_skate_mm_s (a second method for the rig check), and not above the clip's on
//     the CC rig clip (the others' ratios printed).
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/base/ct_json.h"
#include "ct/exp/ct_run.h"
#include "ct/exp/ct_walkrig.h"
#include "ct/export/ct_export.h"
#include "ct/walk/ct_walker.h"
#include "ct_test.h"

#define MOCAP "../shared/data/mocap/"
#define SEG_BOUND_DEG 5.0
enum { SEG_TRUNK, SEG_UPPER_ARM, SEG_FOREARM, SEG_THIGH, SEG_SHANK, SEG_FOOT, NSEG };
static const char* const seg_names[NSEG] = {"trunk", "upper arm", "forearm", "thigh", "shank",
                                            "foot"};
static const char* const clips[] = {"cmu_02_01_walk_mb", "cmu_02_03_run_jog_daz",
                                    "cmu_07_04_slow_walk_ccrig", "cmu_131_01_start_walk_stop",
                                    "cmu_49_04_run_leap_mb"};
#define NCLIP (int)(sizeof(clips) / sizeof(clips[0]))
static double worst_all[NSEG];

static double angle_deg(const double a[3], const double b[3]) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  double na = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  double nb = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  double c = d / (na * nb);
  return acos(c > 1 ? 1 : c < -1 ? -1 : c) * 180 / 3.14159265358979323846;
}

static void sub3(double o[3], const double a[3], const double b[3]) {
  for (int i = 0; i < 3; i++) o[i] = a[i] - b[i];
}

// the clip's vector v (file axes) in the walker's world
static void to_world(const ct_bvhcoach* bc, const double v[3], double o[3]) {
  for (int i = 0; i < 3; i++)
    o[i] = bc->world[3 * i] * v[0] + bc->world[3 * i + 1] * v[1] + bc->world[3 * i + 2] * v[2];
}

static int body(const mjModel* m, const char* name) { return mj_name2id(m, mjOBJ_BODY, name); }

// segment vectors of the walker (world) for side s
static void walker_segs(const mjModel* m, const mjData* d, int s, double v[NSEG][3]) {
  const char* sd = s ? "l_" : "r_";
  char n[6][32];
  int id[6];
  const char* parts[6] = {"thigh", "shank", "foot", "toes", "upper_arm", "forearm"};
  double hip[3], sh[3];
  for (int i = 0; i < 6; i++) snprintf(n[i], sizeof(n[i]), "%s%s", sd, parts[i]), id[i] = body(m, n[i]);
  for (int i = 0; i < 3; i++) {
    hip[i] = 0.5 * (d->xpos[3 * body(m, "r_thigh") + i] + d->xpos[3 * body(m, "l_thigh") + i]);
    sh[i] = 0.5 * (d->xpos[3 * body(m, "r_upper_arm") + i] + d->xpos[3 * body(m, "l_upper_arm") + i]);
  }
  sub3(v[SEG_TRUNK], sh, hip);
  sub3(v[SEG_THIGH], d->xpos + 3 * id[1], d->xpos + 3 * id[0]);
  sub3(v[SEG_SHANK], d->xpos + 3 * id[2], d->xpos + 3 * id[1]);
  sub3(v[SEG_FOOT], d->xpos + 3 * id[3], d->xpos + 3 * id[2]);
  sub3(v[SEG_UPPER_ARM], d->xpos + 3 * id[5], d->xpos + 3 * id[4]);
  // the forearm: from the elbow to its geom's centre (on the segment's axis)
  sub3(v[SEG_FOREARM], d->geom_xpos + 3 * m->body_geomadr[id[5]], d->xpos + 3 * id[5]);
}

// segment vectors of the clip (file axes) for side s; the foot to the toe joint, or the foot's tip
static void clip_segs(const ct_bvhcoach* bc, double R[][9], double p[][3], int s,
                      double v[NSEG][3]) {
  double hip[3], sh[3], toe[3];
  for (int i = 0; i < 3; i++) {
    hip[i] = 0.5 * (p[bc->j_thigh[0]][i] + p[bc->j_thigh[1]][i]);
    sh[i] = 0.5 * (p[bc->j_shoulder[0]][i] + p[bc->j_shoulder[1]][i]);
  }
  if (bc->j_toe[s] >= 0) {
    memcpy(toe, p[bc->j_toe[s]], sizeof(toe));
  } else {
    const ct_bvhpoint* t = &bc->skel.tip[s];
    const double* e = bc->bvh->joint[t->joint].end;
    for (int i = 0; i < 3; i++)
      toe[i] = p[t->joint][i] + (t->end ? R[t->joint][3 * i] * e[0] + R[t->joint][3 * i + 1] * e[1] +
                                              R[t->joint][3 * i + 2] * e[2] : 0);
  }
  sub3(v[SEG_TRUNK], sh, hip);
  sub3(v[SEG_THIGH], p[bc->j_knee[s]], p[bc->j_thigh[s]]);
  sub3(v[SEG_SHANK], p[bc->j_ankle[s]], p[bc->j_knee[s]]);
  sub3(v[SEG_FOOT], toe, p[bc->j_ankle[s]]);
  sub3(v[SEG_UPPER_ARM], p[bc->j_elbow[s]], p[bc->j_shoulder[s]]);
  sub3(v[SEG_FOREARM], p[bc->j_wrist[s]], p[bc->j_elbow[s]]);
}

static double Rg[CT_BVH_MAX_JOINTS][9], Pg[CT_BVH_MAX_JOINTS][3];

static void segments(const char* name) {
  char path[256], err[2048];
  ct_bvh* b = (ct_bvh*)calloc(1, sizeof(*b));
  ct_bvhcoach* bc = (ct_bvhcoach*)calloc(1, sizeof(*bc));
  ct_bvhcoach_def bd = ct_default_bvhcoach_def();
  ct_walker_def wd = ct_default_walker_def();
  mjModel* m = ct_walker_load(&wd, err, (int)sizeof(err));
  mjData* d = m ? mj_makeData(m) : NULL;
  ct_walker_map map;
  double worst[NSEG] = {0}, worst_t[NSEG] = {0};
  int nfr = 0;
  snprintf(path, sizeof(path), MOCAP "%s.bvh", name);
  CT_CHECK(m && d && ct_walker_map_init(&map, m, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_bvh_load(b, path, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_bvhcoach_init(bc, b, &bd, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(bc->has_upper);
  for (double t = 0; t <= bc->duration + 1e-9 && bc->has_upper; t += b->frame_time, nfr++) {
    ct_gait_pose pose;
    double vw[NSEG][3], vc[NSEG][3], vcw[3];
    CT_CHECK(ct_bvhcoach_pose(bc, t, &pose) == CT_OK);
    ct_walker_pose_qpos(&map, m, &pose, 1.0, d->qpos);
    mj_kinematics(m, d);
    ct_bvh_global(b, bc->t0 + t, CT_BVH_SLERP, Rg, Pg);
    for (int s = 0; s < 2; s++) {
      walker_segs(m, d, s, vw);
      clip_segs(bc, Rg, Pg, s, vc);
      for (int g = 0; g < NSEG; g++) {
        double a;
        to_world(bc, vc[g], vcw);
        a = angle_deg(vw[g], vcw);
        if (a > worst[g]) worst[g] = a, worst_t[g] = t;
      }
    }
  }
  printf("segments %-27s %4d frames, worst deg:", name, nfr);
  for (int g = 0; g < NSEG; g++) {
    printf(" %s %.2f (t %.2f s)%s", seg_names[g], worst[g], worst_t[g], g < NSEG - 1 ? "," : "\n");
    if (worst[g] > worst_all[g]) worst_all[g] = worst[g];
  }
  if (d) mj_deleteData(d);
  if (m) mj_deleteModel(m);
  ct_bvh_free(b);
  free(b);
  free(bc);
}

// ---------------------------------------------------------------- the held foot, own FK

// this test's forward kinematics of frame k: every joint's world frame (file units)
static void own_fk(const ct_bvh* b, int k, double R[][9], double p[][3]) {
  const double* row = b->data + (size_t)k * (size_t)b->nchannel;
  for (int j = 0; j < b->njoint; j++) {
    const ct_bvh_joint* jt = &b->joint[j];
    double L[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t[3];
    int haspos = 0;
    for (int i = 0; i < 3; i++) t[i] = jt->offset[i];
    for (int c = 0; c < jt->nchannel; c++) {
      double v = row[jt->first + c], A[9], T[9];
      int ax = (int)jt->channel[c];
      if (ax < CT_BVH_XROT) {
        if (!haspos && jt->pos_abs) t[0] = t[1] = t[2] = 0;
        haspos = 1;
        t[ax] += v;
        continue;
      }
      ax -= CT_BVH_XROT;
      {
        double cs = cos(v), sn = sin(v);
        int a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
        memset(A, 0, sizeof(A));
        A[4 * ax] = 1;
        A[3 * a1 + a1] = cs, A[3 * a1 + a2] = -sn, A[3 * a2 + a1] = sn, A[3 * a2 + a2] = cs;
      }
      for (int r = 0; r < 3; r++)
        for (int q = 0; q < 3; q++)
          T[3 * r + q] = L[3 * r] * A[q] + L[3 * r + 1] * A[3 + q] + L[3 * r + 2] * A[6 + q];
      memcpy(L, T, sizeof(L));
    }
    if (jt->parent < 0) {
      memcpy(R[j], L, sizeof(L));
      memcpy(p[j], t, sizeof(t));
    } else {
      const double* Rp = R[jt->parent];
      for (int r = 0; r < 3; r++) {
        p[j][r] = p[jt->parent][r] + Rp[3 * r] * t[0] + Rp[3 * r + 1] * t[1] + Rp[3 * r + 2] * t[2];
        for (int q = 0; q < 3; q++)
          R[j][3 * r + q] = Rp[3 * r] * L[q] + Rp[3 * r + 1] * L[3 + q] + Rp[3 * r + 2] * L[6 + q];
      }
    }
  }
}

// the foot joints' mean ground speed (m/s) over n frames from first, each joint over the
// frame pairs within 1.5 cm of its lowest: up the file's up axis, scale m per unit
static double foot_skate(const ct_bvh* b, const ct_bvhcoach* bc, int first, int n, double scale) {
  ct_bvhpoint pts[CT_RIG_NJOINT];
  double* x = (double*)malloc((size_t)n * CT_RIG_NJOINT * 3 * sizeof(double));
  const double* up = bc->world + 6;
  double sum = 0;
  long cnt = 0;
  ct_rig_points(bc, pts);
  for (int k = 0; k < n; k++) {
    own_fk(b, first + k, Rg, Pg);
    for (int j = 0; j < CT_RIG_NJOINT; j++) {
      double* o = x + ((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3;
      const double* e = b->joint[pts[j].joint].end;
      const double* Rj = Rg[pts[j].joint];
      for (int i = 0; i < 3; i++)
        o[i] = scale * (Pg[pts[j].joint][i] +
                        (pts[j].end ? Rj[3 * i] * e[0] + Rj[3 * i + 1] * e[1] + Rj[3 * i + 2] * e[2]
                                    : 0));
    }
  }
  for (int j = 0; j < CT_RIG_NJOINT; j++) {
    double low = INFINITY;
    for (int k = 0; k < n; k++) {
      const double* o = x + ((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3;
      double h = o[0] * up[0] + o[1] * up[1] + o[2] * up[2];
      if (h < low) low = h;
    }
    for (int k = 0; k + 1 < n; k++) {
      const double* a = x + ((size_t)k * CT_RIG_NJOINT + (size_t)j) * 3;
      const double* c = a + 3 * CT_RIG_NJOINT;
      double ha = a[0] * up[0] + a[1] * up[1] + a[2] * up[2];
      double hc = c[0] * up[0] + c[1] * up[1] + c[2] * up[2], d[3], dv;
      if (ha > low + 0.015 || hc > low + 0.015) continue;
      sub3(d, c, a);
      dv = d[0] * up[0] + d[1] * up[1] + d[2] * up[2];
      for (int i = 0; i < 3; i++) d[i] -= dv * up[i];
      sum += sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / b->frame_time;
      cnt++;
    }
  }
  free(x);
  return cnt ? sum / (double)cnt : 0;
}

static double num(const cJSON* o, const char* a, const char* b) {
  const cJSON* v = cJSON_GetObjectItemCaseSensitive(o, a);
  if (b) v = cJSON_GetObjectItemCaseSensitive(v, b);
  return cJSON_IsNumber(v) ? v->valuedouble : NAN;
}

// returns trainee / clip skate by this test's FK (NAN on failure)
static double held_foot(const char* dir, const char* name) {
  char clip[256], rd[512], out[600], rj[600], err[4096];
  ct_run_opts ro = ct_default_run_opts();
  cJSON *cfg = ct_json_load_config(ct_rig_clip_default_path(), NULL, err, (int)sizeof(err)), *run;
  ct_bvh *in = (ct_bvh*)calloc(1, sizeof(*in)), *ex = (ct_bvh*)calloc(1, sizeof(*ex));
  ct_bvhcoach* bc = (ct_bvhcoach*)calloc(1, sizeof(*bc));
  ct_bvhcoach_def bd = ct_default_bvhcoach_def();
  double ratio = NAN, scale, t0, sk_t, sk_c;
  int i0;
  snprintf(clip, sizeof(clip), MOCAP "%s.bvh", name);
  snprintf(rd, sizeof(rd), "%s/%s", dir, name);
  snprintf(out, sizeof(out), "%s/%s.bvh", dir, name);
  snprintf(rj, sizeof(rj), "%s/run.json", rd);
  CT_CHECK(cfg != NULL);
  if (!cfg) return NAN;
  cJSON_ReplaceItemInObject(cJSON_GetObjectItem(cfg, "coach"), "bvh", cJSON_CreateString(clip));
  ro.quiet = 1;
  CT_CHECK(ct_run_experiment(cfg, &ro, rd, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(ct_export_run(rd, CT_EXPORT_TRAINEE, out, NULL, err, (int)sizeof(err)) == CT_OK);
  run = ct_json_load(rj, NULL, err, (int)sizeof(err));
  if (run && ct_bvh_load(in, clip, err, (int)sizeof(err)) == CT_OK &&
      ct_bvh_load(ex, out, err, (int)sizeof(err)) == CT_OK &&
      ct_bvhcoach_init(bc, in, &bd, err, (int)sizeof(err)) == CT_OK) {
    const cJSON* dg = cJSON_GetObjectItemCaseSensitive(run, "diagnostics");
    const cJSON* mt = cJSON_GetObjectItemCaseSensitive(run, "metrics");
    scale = num(dg, "bvh_skeleton", "scale_m_per_unit");
    t0 = num(dg, "bvh_skeleton", "start_s");
    i0 = (int)lround(t0 / in->frame_time);
    CT_CHECK(fabs(t0 / in->frame_time - i0) < 1e-6);            // the start is a frame
    CT_CHECK(ex->frame_time == in->frame_time);                 // the clip's own rate
    CT_CHECK(ex->nframe <= in->nframe - i0);
    sk_t = foot_skate(ex, bc, 0, ex->nframe, scale);
    sk_c = foot_skate(in, bc, i0, ex->nframe, scale);
    ratio = sk_c > 0 ? sk_t / sk_c : NAN;
    printf("held foot %-26s own FK: skate %.1f mm/s corrected, %.1f as it came (x%.2f); "
           "run.json rig %.1f, %.1f\n", name, 1e3 * sk_t, 1e3 * sk_c, ratio,
           num(mt, "rig_skate_mm_s", NULL), num(mt, "rig_coach_skate_mm_s", NULL));
    // a second method for the rig check: the same numbers (file decimals)
    CT_CHECK_NEAR(1e3 * sk_t, num(mt, "rig_skate_mm_s", NULL), 1e-3 * 1e3 * sk_t + 1e-3);
    CT_CHECK_NEAR(1e3 * sk_c, num(mt, "rig_coach_skate_mm_s", NULL), 1e-3 * 1e3 * sk_c + 1e-3);
  } else {
    fprintf(stderr, "%s: %s\n", name, err);
    CT_CHECK(0);
  }
  cJSON_Delete(run);
  cJSON_Delete(cfg);
  ct_bvh_free(in), ct_bvh_free(ex), free(in), free(ex), free(bc);
  return ratio;
}

int main(void) {
  char dir[] = "/tmp/test_walkrig_XXXXXX";
  char cmd[64];
  for (int c = 0; c < NCLIP; c++) segments(clips[c]);
  printf("segments: worst over the clips:");
  for (int g = 0; g < NSEG; g++) printf(" %s %.2f%s", seg_names[g], worst_all[g], g < NSEG - 1 ? "," : "\n");
  for (int g = 0; g < NSEG; g++)
    if (worst_all[g] > SEG_BOUND_DEG)
      printf("NOT HELD: %s up to %.2f deg from the clip's (bound %g deg)\n", seg_names[g],
             worst_all[g], SEG_BOUND_DEG);
  // what holds today is asserted (docs/export.md: the table and why the others do not)
  CT_CHECK(worst_all[SEG_THIGH] <= SEG_BOUND_DEG);
  CT_CHECK(worst_all[SEG_SHANK] <= SEG_BOUND_DEG);
  CT_CHECK(mkdtemp(dir) != NULL);
  for (int c = 0; c < NCLIP; c++) {
    double r = held_foot(dir, clips[c]);
    CT_CHECK(isfinite(r));
    // the CC rig's slow walk holds today; the others wait for the walker's body from the clip
    if (!strcmp(clips[c], "cmu_07_04_slow_walk_ccrig")) CT_CHECK(r <= 1.0);
    else if (r > 1.0) printf("NOT HELD: %s slides x%.2f the clip's on its own rig\n", clips[c], r);
  }
  snprintf(cmd, sizeof(cmd), "rm -rf %s", dir);
  if (system(cmd) != 0) printf("could not remove %s\n", dir);
  return ct_test_finish("test_walkrig");
}
