// test_export.c: `ct export`'s library (ct_export.h, docs/export.md), on real runs written by
// ct_run_experiment and replayed in memory for their MuJoCo frames:
//   - a Boulic run (legs x1.05) in the walker's skeleton, read back with ct_bvh and its
//     forward kinematics: the four points of each foot at every frame against the trainee's
//     (and the coach's) MuJoCo sites, within 0.5 mm; frames and frame time;
//   - for every shared clip (four layouts) and two generated ones (the research datasets'
//     layout: a root on the ground, six channels, bones along +X, 30 fps; legs split by rolling
//     joints with twist branches, Z up, centimetres):
//     - the identity: a BVH run with legs x1.0 at the clip's own rate, its coach exported in
//       the clip's hierarchy, gives back the input clip's frames from its automatic start
//       (every angle within 1e-5 deg, position within 1e-6 unit), names, channel orders and
//       OFFSETs;
//     - a BVH run with legs x1.05: the trainee in the clip's hierarchy read back, the four
//       points of each foot carried by the clip's skeleton within 1 mm of the same points
//       posed from the trainee's MuJoCo segment frames (the heel's and foot_base's alone where
//       the clip has no toe joint, whose toes cannot hold the trainee's); the upper body
//       carried onto the walker (trunk and arms move) and left alone by the correction (trainee
//       = coach there), every joint outside the legs and the root written as the coach's;
//   - bad input: no trajectory, no run.json, a trajectory cut short, an unknown structure:
//     an error naming the file and nothing written (a previous file kept).
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ct/base/ct_clock.h"
#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct/exp/ct_walktraj.h"
#include "ct/export/ct_export.h"
#include "ct/exp/ct_run.h"
#include "ct/math/ct_mat3.h"
#include "ct/walk/ct_walkbvh.h"
#include "ct_test.h"
#include "ct_test_bvhgen.h"

#define MOCAP "../shared/data/mocap/"
#define MAXF 260
#define NB 24   // bodies kept (the walker has 17)

static char dir[] = "/tmp/test_export_XXXXXX";

// ---------------------------------------------------------------- runs and their replay

typedef struct rec_ {
  int n, nbody, nq;
  double site[MAXF][2][2][4][3];        // [frame][trainee, coach][side][point]
  double xpos[MAXF][2][NB][3], xmat[MAXF][2][NB][9];
  double qpos[MAXF][2][40];
  ct_walker_map map;
  int mapped;
} rec;

static rec R1;

static void on_frame(void* user, const mjModel* m, const mjData* coach, const mjData* trainee,
                     const ct_walk_frame* fr) {
  rec* r = (rec*)user;
  char err[256];
  (void)fr;
  if (!r->mapped) r->mapped = ct_walker_map_init(&r->map, m, err, (int)sizeof(err)) == CT_OK;
  if (r->n >= MAXF || m->nbody > NB || m->nq > 40) return;
  r->nbody = m->nbody;
  r->nq = m->nq;
  for (int b = 0; b < 2; b++) {
    const mjData* d = b ? coach : trainee;
    for (int s = 0; s < 2; s++)
      for (int p = 0; p < 4; p++) mju_copy3(r->site[r->n][b][s][p], d->site_xpos + 3 * r->map.site[s][p]);
    for (int i = 0; i < m->nbody; i++) {
      mju_copy3(r->xpos[r->n][b][i], d->xpos + 3 * i);
      mju_copy(r->xmat[r->n][b][i], d->xmat + 9 * i, 9);
    }
    mju_copy(r->qpos[r->n][b], d->qpos, m->nq);
  }
  r->n++;
}

// run the config into dir/name (run.json, trajectory.csv) and replay it into r
static int make_run(const char* text, const char* name, rec* r, char* rundir, ct_walkexp_def* def) {
  char err[2048];
  cJSON* cfg = cJSON_Parse(text);
  ct_run_opts o = ct_default_run_opts();
  cJSON *mt = NULL, *dg = NULL;
  ct_cfg c;
  ct_cfg_obj root;
  int ok;
  snprintf(rundir, 600, "%s/%s", dir, name);
  o.quiet = 1;
  o.source = name;
  ok = cfg && ct_run_validate(cfg, &o, err, (int)sizeof(err)) == CT_OK &&
       ct_run_experiment(cfg, &o, rundir, err, (int)sizeof(err)) == CT_OK;
  if (ok) {
    *def = ct_default_walkexp_def();
    ct_cfg_begin(&c, name, err, (int)sizeof(err));
    ct_cfg_root(&c, cfg, &root);
    ct_cfg_accept(&root, "experiment");
    ok = ct_walkexp_read(&c, &root, def) && ct_cfg_finish(&c, &root);
    def->trajectory = 0;
    memset(r, 0, sizeof(*r));
    ok = ok && ct_walkexp_run(def, NULL, 1, on_frame, r, &mt, &dg, err, (int)sizeof(err)) == CT_OK;
  }
  if (!ok) fprintf(stderr, "%s: %s\n", name, err);
  CT_CHECK(ok);
  cJSON_Delete(cfg);
  cJSON_Delete(mt);
  cJSON_Delete(dg);
  return ok;
}

static int export_load(const char* rundir, ct_export_structure st, const char* file, ct_bvh* b) {
  char path[700], err[2048];
  ct_export_info info;
  ct_export_def def = ct_default_export_def();
  def.structure = st;
  def.run_rate = 1;   // compared frame by frame with the run's
  snprintf(path, sizeof(path), "%s/%s", dir, file);
  if (ct_export_run_def(rundir, &def, path, &info, err, (int)sizeof(err)) != CT_OK ||
      ct_bvh_load(b, path, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "%s: %s\n", file, err);
    CT_CHECK(0);
    return 0;
  }
  CT_CHECK(info.frames == b->nframe && info.channels == b->nchannel);
  remove(path);
  return 1;
}

// x_parent = p + R v
static void apply(double out[3], const double R[9], const double p[3], const double v[3]) {
  double t[3];
  for (int i = 0; i < 3; i++) t[i] = p[i] + R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
  mju_copy3(out, t);
}

// ---------------------------------------------------------------- the walker's skeleton

static void test_boulic(void) {
  static ct_bvh b;
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  char rundir[600], err[512];
  ct_walkexp_def def;
  mjModel* m;
  double worst[2] = {0, 0};
  if (!make_run("{\"experiment\": \"walk\", \"duration\": 2, \"fps\": 100, \"walker\": "
                "{\"leg_scale\": 1.05}, \"coach\": {\"source\": \"boulic\"}, \"output\": "
                "{\"trajectory\": true}}", "boulic", &R1, rundir, &def))
    return;
  m = ct_walker_load(&def.walker, err, (int)sizeof(err));
  for (int body = 0; body < 2 && m; body++) {
    if (!export_load(rundir, (ct_export_structure)body, "boulic.bvh", &b)) continue;
    CT_CHECK(b.nframe == 200 && R1.n == 200 && fabs(b.frame_time - 0.01) < 1e-12);
    for (int k = 0; k < b.nframe && k < R1.n; k++) {
      ct_bvh_global(&b, k * b.frame_time, CT_BVH_LINEAR, R, p);
      for (int s = 0; s < 2; s++)
        for (int q = 0; q < 4; q++) {
          int site = R1.map.site[s][q], j = ct_bvh_find(&b, m->names + m->name_bodyadr[m->site_bodyid[site]]);
          double o[3], x[3];
          ct_walkbvh_to_file(m->site_pos + 3 * site, o);
          apply(x, R[j], p[j], o);
          // file (X, Y, Z) = walker (y, z, x)
          worst[body] = fmax(worst[body], fabs(x[2] - R1.site[k][body][s][q][0]));
          worst[body] = fmax(worst[body], fabs(x[0] - R1.site[k][body][s][q][1]));
          worst[body] = fmax(worst[body], fabs(x[1] - R1.site[k][body][s][q][2]));
        }
    }
    ct_bvh_free(&b);
  }
  printf("Boulic run, walker skeleton read back: foot points within %.3g mm (trainee), "
         "%.3g mm (coach), max over %d frames\n", 1e3 * worst[0], 1e3 * worst[1], R1.n);
  CT_CHECK(worst[0] < 0.5e-3 && worst[1] < 0.5e-3);
  if (m) mj_deleteModel(m);
}

// ---------------------------------------------------------------- the clip's hierarchy

// the clips of the round trips: every shared clip (four layouts), and the motion of 02_01 in
// the research datasets' layout and with MakeHuman-like split legs (ct_test_bvhgen.h),
// written to the test's directory
typedef struct {
  const char* name;
  char path[700];
} clip_file;

static clip_file clip_files[8];
static int nclip_files;

static void add_generated(const ct_bvh* src, const char* name, const gen_opts* o) {
  static gen_layout L;
  char* text;
  char err[512];
  clip_file* f = &clip_files[nclip_files];
  gen_layout_of(src, o, &L);
  text = gen_text(src, &L);
  f->name = name;
  snprintf(f->path, sizeof(f->path), "%s/%s.bvh", dir, name);
  CT_CHECK(text && ct_write_atomic(f->path, text, strlen(text), err, (int)sizeof(err)) == CT_OK);
  free(text);
  nclip_files++;
}

static void make_clip_files(void) {
  static const char* const shared[] = {"cmu_131_01_start_walk_stop", "cmu_02_01_walk_mb",
                                       "cmu_49_04_run_leap_mb", "cmu_02_03_run_jog_daz",
                                       "cmu_07_04_slow_walk_ccrig"};
  static ct_bvh src;
  char err[512];
  gen_opts research = {.rename = gen_research_names, .ground_root = 1, .six = 1, .along_x = 1,
                       .drop = "HipJoint", .fps = 30, .t_first = 0.5, .order = "XYZ",
                       .scale = 0.056444};
  gen_opts split = {.split_legs = 1, .twist = 1, .z_up = 1, .scale = 5.6444};
  for (int i = 0; i < 5; i++) {
    clip_files[nclip_files].name = shared[i];
    snprintf(clip_files[nclip_files].path, sizeof(clip_files[0].path), MOCAP "%s.bvh", shared[i]);
    nclip_files++;
  }
  CT_CHECK(ct_bvh_load(&src, MOCAP "cmu_02_01_walk_mb.bvh", err, (int)sizeof(err)) == CT_OK);
  if (!src.data) return;
  add_generated(&src, "research_layout", &research);
  add_generated(&src, "split_legs_zup_cm", &split);
  ct_bvh_free(&src);
}

// the coach of a clip exported at the clip's own rate gives back the clip's frames from its
// start (the automatic one): every channel, and the hierarchy
static void test_identity(const clip_file* cf) {
  static ct_bvh clip, b;
  static ct_bvhcoach bc;
  char rundir[600], err[2048], cfg[1200], name[160];
  ct_walkexp_def def;
  ct_bvhcoach_def bd = ct_default_bvhcoach_def();
  double worst_rot = 0, worst_pos = 0;
  int start;
  CT_CHECK(ct_bvh_load(&clip, cf->path, err, (int)sizeof(err)) == CT_OK &&
           ct_bvhcoach_init(&bc, &clip, &bd, err, (int)sizeof(err)) == CT_OK);
  if (!clip.data) return;
  start = bc.skel.ref_frames;
  snprintf(cfg, sizeof(cfg), "{\"experiment\": \"walk\", \"duration\": 1, \"fps\": %.17g, "
           "\"coach\": {\"source\": \"bvh\", \"bvh\": \"%s\"}, \"output\": {\"trajectory\": true}}",
           1.0 / clip.frame_time, cf->path);
  snprintf(name, sizeof(name), "identity_%s", cf->name);
  if (!make_run(cfg, name, &R1, rundir, &def) || !export_load(rundir, CT_EXPORT_COACH, "identity.bvh", &b)) {
    ct_bvh_free(&clip);
    return;
  }
  CT_CHECK(b.njoint == clip.njoint && b.nchannel == clip.nchannel);
  CT_CHECK(fabs(b.frame_time - clip.frame_time) < 1e-12);
  for (int j = 0; j < b.njoint && j < clip.njoint; j++) {
    CT_CHECK(!strcmp(b.joint[j].name, clip.joint[j].name) && b.joint[j].parent == clip.joint[j].parent);
    CT_CHECK(!memcmp(b.joint[j].channel, clip.joint[j].channel, sizeof(b.joint[j].channel)));
    for (int i = 0; i < 3; i++) CT_CHECK(fabs(b.joint[j].offset[i] - clip.joint[j].offset[i]) < 1e-8);
  }
  for (int k = 0; k < b.nframe && k + start < clip.nframe && b.nchannel == clip.nchannel; k++)
    for (int j = 0; j < b.njoint; j++)
      for (int c = 0; c < b.joint[j].nchannel; c++) {
        size_t i = (size_t)b.joint[j].first + (size_t)c;
        double d = fabs(b.data[(size_t)k * b.nchannel + i] - clip.data[(size_t)(k + start) * clip.nchannel + i]);
        if (b.joint[j].channel[c] >= CT_BVH_XROT) worst_rot = fmax(worst_rot, d * 180 / CT_PI);
        else worst_pos = fmax(worst_pos, d);
      }
  printf("identity %-28s (coach, legs 1.0, clip hierarchy, %3d joints): channels within %.3g deg, "
         "%.3g units of the input clip over %d frames from frame %d\n", cf->name, b.njoint, worst_rot,
         worst_pos, b.nframe, start);
  CT_CHECK(worst_rot < 1e-5 && worst_pos < 1e-6);
  ct_bvh_free(&b);
  ct_bvh_free(&clip);
}

// R = Ry(a) Rx(b) Rz(c): b and c
static void yxz_bc(const double R[9], double* b, double* c) {
  double s = -R[5];
  *b = asin(s > 1 ? 1 : s < -1 ? -1 : s);
  *c = atan2(R[3], R[4]);
}

static void rxz(double out[9], double b, double c) {
  double cb = cos(b), sb = sin(b), cc = cos(c), sc = sin(c);
  const double X[9] = {1, 0, 0, 0, cb, -sb, 0, sb, cb}, Z[9] = {cc, -sc, 0, sc, cc, 0, 0, 0, 1};
  ctu_mat3_mul(out, X, Z);
}

// the global frame joint `role` needs for joint `carrier` below it to have frame G, the clip's
// local rotations Rl of the joints between them kept
static void through(const ct_bvh* b, int role, int carrier, const double Rl[][9], const double G[9],
                    double out[9]) {
  double P[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int j = carrier; j != role && j >= 0; j = b->joint[j].parent) ctu_mat3_mul(P, Rl[j], P);
  ctu_mat3_mul_nt(out, G, P);
}

// the clip's skeleton (offsets off) posed from the walker's frames of frame k: the segments'
// anatomical frames = the walker bodies' (in the file's world) with the clip's dropped angles
// (knee and toes off-axis, the foot about its sole normal) on the joints that carry them, the
// pelvis's turning the root, the other joints the clip's, the hip midpoint at the walker's
// pelvis; Rg, pg the joints' global frames (file units)
static void pose_from_walker(const ct_bvhcoach* bc, const ct_walker_map* map, int k, double t,
                             double pelvis_z, const double (*off)[3], double Rg[][9], double pg[][3]) {
  static double Rc[CT_BVH_MAX_JOINTS][9], pc[CT_BVH_MAX_JOINTS][3], Rl[CT_BVH_MAX_JOINTS][9], pl[CT_BVH_MAX_JOINTS][3];
  static double Gset[CT_BVH_MAX_JOINTS][9];
  const ct_bvh* b = bc->bvh;
  double Aw[5][9], A[5][9], Ac[5][9], rel[9], Rr[9], bb, cc, mid[3], v[3], G[9];
  int set[CT_BVH_MAX_JOINTS] = {0};
  ct_bvh_global(b, bc->t0 + t, bc->def.interp, Rc, pc);
  ct_bvh_local(b, bc->t0 + t, bc->def.interp, Rl, pl);
  ctu_mat3_mul_tn(Aw[0], bc->world, R1.xmat[k][0][map->pelvis_body]);
  ctu_mat3_mul_nt(G, Aw[0], bc->C_pelvis);
  through(b, 0, bc->j_pelvis, (const double(*)[9])Rl, G, Gset[0]);
  set[0] = 1;
  for (int s = 0; s < 2; s++) {
    const int body[4] = {map->thigh_body[s], map->shank_body[s], map->foot_body[s], map->toes_body[s]};
    const int role[4] = {bc->j_thigh[s], bc->j_knee[s], bc->j_ankle[s], bc->j_toe[s]};
    const int car[4] = {bc->c_thigh[s], bc->c_shank[s], bc->c_foot[s], bc->j_toe[s]};
    const double* C[4] = {bc->C_thigh[s], bc->C_shank[s], bc->C_foot[s], bc->C_toe[s]};
    int nseg = bc->j_toe[s] >= 0 ? 4 : 3;
    for (int q = 0; q < nseg; q++) {
      ctu_mat3_mul_tn(Aw[q + 1], bc->world, R1.xmat[k][0][body[q]]);
      ctu_mat3_mul(Ac[q + 1], Rc[car[q]], C[q]);
    }
    memcpy(A[1], Aw[1], sizeof(A[1]));
    for (int q = 2; q < nseg + 1; q++) {
      ctu_mat3_mul_tn(rel, Ac[q - 1], Ac[q]);  // the clip's relative rotation: its dropped angles
      yxz_bc(rel, &bb, &cc);
      if (q == 3) bb = 0;             // the ankle's b is the walker's inversion
      rxz(Rr, bb, cc);
      ctu_mat3_mul_tn(rel, Aw[q - 1], Aw[q]);  // the walker's relative rotation
      ctu_mat3_mul(A[q], A[q - 1], rel);
      ctu_mat3_mul(A[q], A[q], Rr);
    }
    for (int q = 0; q < nseg; q++) {
      ctu_mat3_mul_nt(G, A[q + 1], C[q]);
      through(b, role[q], car[q], (const double(*)[9])Rl, G, Gset[role[q]]);
      set[role[q]] = 1;
    }
  }
  for (int j = 0; j < b->njoint; j++) {
    int pa = b->joint[j].parent;
    if (set[j]) memcpy(Rg[j], Gset[j], sizeof(Rg[j]));
    else if (pa >= 0) ctu_mat3_mul(Rg[j], Rg[pa], Rl[j]);
    else memcpy(Rg[j], Rl[j], sizeof(Rg[j]));
    if (pa < 0) {
      pg[j][0] = pg[j][1] = pg[j][2] = 0;
      continue;
    }
    for (int i = 0; i < 3; i++) v[i] = off[j][i] + pl[j][i] - b->joint[j].offset[i];
    apply(pg[j], Rg[pa], pg[pa], v);
  }
  {
    const double* x = R1.xpos[k][0][map->pelvis_body];
    double w[3] = {x[0], x[1], x[2] - pelvis_z};
    for (int i = 0; i < 3; i++)  // world^T w
      mid[i] = bc->world[i] * w[0] + bc->world[3 + i] * w[1] + bc->world[6 + i] * w[2];
  }
  for (int i = 0; i < 3; i++) v[i] = bc->origin[i] + mid[i] / bc->scale - 0.5 * (pg[bc->j_thigh[0]][i] + pg[bc->j_thigh[1]][i]);
  for (int j = 0; j < b->njoint; j++)
    for (int i = 0; i < 3; i++) pg[j][i] += v[i];
}

// the four points of each foot on the clip's skeleton: the walker's sites in the foot's and
// the toes' anatomical frames (m / scale), at the clip's ankle and toe joints; *n the points
// (the toes' only when the clip has toe joints)
static void clip_points(const ct_bvhcoach* bc, const mjModel* m, const ct_walker_map* map,
                        const double Rg[][9], const double pg[][3], double pts[2][4][3], int ok[2][4]) {
  for (int s = 0; s < 2; s++)
    for (int q = 0; q < 4; q++) {
      int site = map->site[s][q], toes = m->site_bodyid[site] == map->toes_body[s];
      int j = toes ? bc->j_toe[s] : bc->j_ankle[s], c = toes ? bc->j_toe[s] : bc->c_foot[s];
      const double* C = toes ? bc->C_toe[s] : bc->C_foot[s];
      double o[3], A[9];
      ok[s][q] = j >= 0;
      if (j < 0) continue;
      for (int i = 0; i < 3; i++) o[i] = m->site_pos[3 * site + i] / bc->scale;
      ctu_mat3_mul(A, Rg[c], C);
      apply(pts[s][q], A, pg[j], o);
    }
}

// a BVH run with legs x1.05: the trainee in the clip's hierarchy read back: the four points
// of each foot carried by the clip's skeleton within 1 mm of the same points posed from the
// trainee's MuJoCo segment frames; the upper body carried onto the walker and left alone by
// the correction, every joint outside the legs and the pelvis written as the coach's
static void test_clip_trainee(const clip_file* cf) {
  static ct_bvh clip, tr, co;
  static double Rg[CT_BVH_MAX_JOINTS][9], pg[CT_BVH_MAX_JOINTS][3], Rb[CT_BVH_MAX_JOINTS][9],
      pb[CT_BVH_MAX_JOINTS][3], off[CT_BVH_MAX_JOINTS][3];
  static ct_bvhcoach bc;
  char rundir[600], err[2048], cfg[1200], name[160];
  ct_walkexp_def def;
  ct_bvhcoach_def bd;
  cJSON* run;
  mjModel* m;
  double worst = 0, geo = 0, upper_diff = 0, upper_max = 0, kept = 0, pelvis_z = 0, toe_dropped = 0;
  snprintf(cfg, sizeof(cfg), "{\"experiment\": \"walk\", \"duration\": 1.2, \"fps\": 100, \"walker\": "
           "{\"leg_scale\": 1.05}, \"coach\": {\"source\": \"bvh\", \"bvh\": \"%s\"}, \"output\": "
           "{\"trajectory\": true}}", cf->path);
  snprintf(name, sizeof(name), "trainee_%s", cf->name);
  if (!make_run(cfg, name, &R1, rundir, &def)) return;
  {
    char path[700];
    const cJSON* pz;
    snprintf(path, sizeof(path), "%s/run.json", rundir);
    run = ct_json_load(path, NULL, err, (int)sizeof(err));
    pz = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(run, "diagnostics"),
                                          "coach_pelvis_z_m");
    CT_CHECK(cJSON_IsNumber(pz));
    if (cJSON_IsNumber(pz)) pelvis_z = pz->valuedouble;
    cJSON_Delete(run);
  }
  bd = ct_walkexp_bvhcoach_def(&def);
  m = ct_walker_load(&def.walker, err, (int)sizeof(err));
  CT_CHECK(m && ct_bvh_load(&clip, cf->path, err, (int)sizeof(err)) == CT_OK &&
           ct_bvhcoach_init(&bc, &clip, &bd, err, (int)sizeof(err)) == CT_OK && bc.has_upper);
  if (!m || !clip.data || !export_load(rundir, CT_EXPORT_TRAINEE, "bvh105.bvh", &tr) ||
      !export_load(rundir, CT_EXPORT_COACH, "bvh105c.bvh", &co)) {
    if (m) mj_deleteModel(m);
    ct_bvh_free(&clip);
    return;
  }
  // the shank's OFFSETs scaled by 1.05, the pelvis's the clip's
  {
    int j = bc.j_ankle[0];
    for (int i = 0; i < 3; i++) CT_CHECK(fabs(tr.joint[j].offset[i] - 1.05 * clip.joint[j].offset[i]) < 1e-6);
    for (int i = 0; i < 3; i++) CT_CHECK(fabs(tr.joint[bc.j_thigh[0]].offset[i] - clip.joint[bc.j_thigh[0]].offset[i]) < 1e-8);
  }
  for (int j = 0; j < tr.njoint; j++) memcpy(off[j], tr.joint[j].offset, sizeof(off[j]));
  for (int k = 0; k < tr.nframe && k < R1.n; k++) {
    double a[2][4][3], b[2][4][3];
    int ok[2][4];
    pose_from_walker(&bc, &R1.map, k, k / def.fps, pelvis_z, (const double(*)[3])off, Rg, pg);
    clip_points(&bc, m, &R1.map, (const double(*)[9])Rg, (const double(*)[3])pg, a, ok);
    ct_bvh_global(&tr, k * tr.frame_time, CT_BVH_LINEAR, Rb, pb);
    clip_points(&bc, m, &R1.map, (const double(*)[9])Rb, (const double(*)[3])pb, b, ok);
    for (int s = 0; s < 2; s++)
      for (int q = 0; q < 4; q++) {
        double w[3], x[3];
        if (!ok[s][q]) continue;
        for (int i = 0; i < 3; i++) {
          worst = fmax(worst, bc.scale * fabs(a[s][q][i] - b[s][q][i]));
          x[i] = b[s][q][i] - bc.origin[i];
        }
        // the clip skeleton's point in the walker's world, against the walker's own site
        for (int i = 0; i < 3; i++)
          w[i] = bc.scale * (bc.world[3 * i] * x[0] + bc.world[3 * i + 1] * x[1] + bc.world[3 * i + 2] * x[2]);
        w[2] += pelvis_z;
        for (int i = 0; i < 3; i++) geo = fmax(geo, fabs(w[i] - R1.site[k][0][s][q][i]));
      }
    // the upper body: carried from the clip, the same in the trainee and the coach
    for (int i = 7; i < 13; i++) {
      int adr = ct_walktraj_qpos_adr(&R1.map, i);
      upper_diff = fmax(upper_diff, fabs(R1.qpos[k][0][adr] - R1.qpos[k][1][adr]));
      upper_max = fmax(upper_max, fabs(R1.qpos[k][0][adr]));
    }
    // a clip without toe joints cannot hold the trainee's toes
    for (int s = 0; s < 2; s++)
      if (bc.j_toe[s] < 0) toe_dropped = fmax(toe_dropped, fabs(R1.qpos[k][0][R1.map.toe_qadr[s]]));
    // every joint outside the pelvis and the legs: the trainee's channels are the coach's
    for (int j = 0; j < tr.njoint; j++) {
      int leg = j == 0;  // the root carries the pelvis
      for (int s = 0; s < 2; s++)
        leg |= j == bc.j_thigh[s] || j == bc.j_knee[s] || j == bc.j_ankle[s] || j == bc.j_toe[s];
      for (int c = 0; !leg && c < tr.joint[j].nchannel; c++) {
        size_t i = (size_t)k * tr.nchannel + (size_t)tr.joint[j].first + (size_t)c;
        kept = fmax(kept, fabs(tr.data[i] - co.data[i]));
      }
    }
  }
  printf("trainee %-29s legs x1.05, clip hierarchy read back: foot points on the clip's skeleton "
         "within %.3g mm of the trainee's segments over %d frames (%.1f mm from the walker's sites);"
         " upper body up to %.0f deg, trainee - coach %.2g; other joints' channels %.2g%s",
         cf->name, 1e3 * worst, tr.nframe, 1e3 * geo, upper_max * 180 / CT_PI, upper_diff, kept,
         toe_dropped > 0 ? "; toes dropped up to " : "\n");
  if (toe_dropped > 0) printf("%.2f deg (no toe joint)\n", toe_dropped * 180 / CT_PI);
  CT_CHECK(worst < 1e-3);
  CT_CHECK(upper_max > 5 * CT_PI / 180 && upper_diff < 1e-12 && kept < 1e-9);
  ct_bvh_free(&tr);
  ct_bvh_free(&co);
  ct_bvh_free(&clip);
  mj_deleteModel(m);
}

// ---------------------------------------------------------------- bad input

static void expect_error(const char* run, ct_export_structure st, const char* needle) {
  char out[700], err[2048] = "";
  char* kept;
  snprintf(out, sizeof(out), "%s/out.bvh", dir);
  ct_write_atomic(out, "previous\n", 9, err, (int)sizeof(err));
  CT_CHECK(ct_export_run(run, st, out, NULL, err, (int)sizeof(err)) != CT_OK);
  if (!strstr(err, needle)) {
    fprintf(stderr, "expected '%s' in: %s\n", needle, err);
    CT_CHECK(0);
  }
  kept = ct_read_file(out, NULL, err, (int)sizeof(err));
  CT_CHECK(kept && !strcmp(kept, "previous\n"));  // nothing written over it
  free(kept);
  remove(out);
}

static void test_bad_input(void) {
  char rundir[600], path[700], bad[700], *text, *cut;
  ct_walkexp_def def;
  // a run without a trajectory
  if (make_run("{\"experiment\": \"walk\", \"duration\": 0.3}", "notraj", &R1, rundir, &def)) {
    snprintf(path, sizeof(path), "%s/trajectory.csv", rundir);
    expect_error(rundir, CT_EXPORT_TRAINEE, path);
  }
  // no run.json
  snprintf(path, sizeof(path), "%s/nothing/run.json", dir);
  snprintf(bad, sizeof(bad), "%s/nothing", dir);
  expect_error(bad, CT_EXPORT_TRAINEE, path);
  // a trajectory cut short, and one without the qpos columns
  if (make_run("{\"experiment\": \"walk\", \"duration\": 0.3, \"output\": {\"trajectory\": "
               "true}}", "cut", &R1, rundir, &def)) {
    char err[512];
    snprintf(path, sizeof(path), "%s/trajectory.csv", rundir);
    text = ct_read_file(path, NULL, err, (int)sizeof(err));
    CT_CHECK(text != NULL);
    if (text) {
      cut = strrchr(text, '\n');
      *cut = 0;
      cut = strrchr(text, '\n');
      cut[1] = 0;  // the last row removed
      ct_write_atomic(path, text, strlen(text), err, (int)sizeof(err));
      expect_error(rundir, CT_EXPORT_COACH, "29 rows, the run has 30 frames");
      cut = strstr(text, ",qpos_t_root_x");
      strcpy(cut, "\n");
      ct_write_atomic(path, text, strlen(text), err, (int)sizeof(err));
      expect_error(rundir, CT_EXPORT_TRAINEE, "no column 'qpos_t_root_x'");
      free(text);
    }
    expect_error(rundir, (ct_export_structure)7, "unknown structure");
  }
  CT_CHECK(ct_export_structure_find("coach") == CT_EXPORT_COACH);
  CT_CHECK(ct_export_structure_find("ghost") == -1);
}

// remove the runs' files
static void cleanup(void) {
  char cmd[700];
  snprintf(cmd, sizeof(cmd), "rm -rf '%s'", dir);
  if (system(cmd) != 0) fprintf(stderr, "cannot remove %s\n", dir);
}

int main(void) {
  if (!mkdtemp(dir)) {
    CT_CHECK(0);
    return ct_test_finish("test_export");
  }
  test_boulic();
  make_clip_files();
  for (int i = 0; i < nclip_files; i++) {
    test_identity(&clip_files[i]);
    test_clip_trainee(&clip_files[i]);
  }
  test_bad_input();
  cleanup();
  return ct_test_finish("test_export");
}
