// test_walker.c: the generated walker compiles for every caricature, stands flat on the floor
// with contacts only at the soles (and near contacts within the margin), its four points per
// foot are in place, every joint sign follows ct_gait_pose, missing names and bad definitions
// are reported by name, and mujoco_models/walker.xml is the default text byte for byte.
// CT_WRITE_MODELS=1 rewrites mujoco_models/walker.xml before comparing.
#include <stdlib.h>
#include <string.h>

#include "ct/kin/ct_model.h"
#include "ct/walk/ct_walker.h"
#include "ct_test.h"

#define TOL 1e-9

typedef struct {
  mjModel* m;
  mjData* d;
  ct_walker_map map;
  ct_walker_dims dims;
} walker;

static int walker_open(walker* w, const ct_walker_def* def) {
  char err[1000] = "";
  w->m = ct_walker_load(def, err, sizeof(err));
  w->d = NULL;
  if (!w->m) {
    fprintf(stderr, "load failed: %s\n", err);
    return 0;
  }
  w->d = mj_makeData(w->m);
  ct_walker_dimensions(def, &w->dims);
  if (ct_walker_map_init(&w->map, w->m, err, sizeof(err)) != CT_OK) {
    fprintf(stderr, "map failed: %s\n", err);
    return 0;
  }
  return 1;
}

static void walker_close(walker* w) {
  if (w->d) mj_deleteData(w->d);
  if (w->m) mj_deleteModel(w->m);
}

// forward kinematics of a pose at pelvis height z
static void pose_fk(walker* w, const ct_gait_pose* pose, double z) {
  ct_walker_pose_qpos(&w->map, w->m, pose, z, w->d->qpos);
  mj_kinematics(w->m, w->d);
}

static const mjtNum* site(const walker* w, int side, int point) {
  return w->d->site_xpos + 3 * w->map.site[side][point];
}

static const mjtNum* body(const walker* w, const char* name) {
  return w->d->xpos + 3 * mj_name2id(w->m, mjOBJ_BODY, name);
}

// copy of the four points of both feet
static void points(const walker* w, double out[2][4][3]) {
  for (int s = 0; s < 2; s++)
    for (int k = 0; k < 4; k++)
      for (int i = 0; i < 3; i++) out[s][k][i] = site(w, s, k)[i];
}

// true if geom g is one of the four sole geoms
static int is_sole(const walker* w, int g) {
  return g == w->map.foot_geom[0] || g == w->map.foot_geom[1] || g == w->map.toes_geom[0] ||
         g == w->map.toes_geom[1];
}

// contacts after collision detection: every one between the floor and a sole geom, at
// distance dist (within tol); returns the number of sole geoms with at least one contact
static int check_contacts(walker* w, double dist, double tol) {
  int touched[4] = {0, 0, 0, 0}, n = 0;
  mj_collision(w->m, w->d);
  for (int i = 0; i < w->d->ncon; i++) {
    const mjContact* c = w->d->contact + i;
    int other = c->geom1 == w->map.floor_geom ? c->geom2 : c->geom1;
    CT_CHECK(c->geom1 == w->map.floor_geom || c->geom2 == w->map.floor_geom);
    CT_CHECK(is_sole(w, other));
    CT_CHECK_NEAR(c->dist, dist, tol);
    for (int s = 0; s < 2; s++) {
      if (other == w->map.foot_geom[s]) touched[2 * s] = 1;
      if (other == w->map.toes_geom[s]) touched[2 * s + 1] = 1;
    }
  }
  for (int k = 0; k < 4; k++) n += touched[k];
  return n;
}

// ---------------------------------------------------------------- definitions and dimensions
static void test_check(void) {
  static const char* const fields[5] = {"height", "leg_scale", "thigh_shank", "foot_scale",
                                        "margin"};
  static const double bad[5][2] = {{0.99, 2.51}, {0.49, 2.01}, {0.49, 2.01}, {0.49, 2.01},
                                   {-0.001, 0.51}};
  ct_walker_def def = ct_default_walker_def();
  char err[256], buf[64];
  CT_CHECK(ct_walker_check(&def, err, sizeof(err)) == CT_OK);
  CT_CHECK(ct_walker_check(NULL, err, sizeof(err)) == CT_ERR_ARG);
  for (int f = 0; f < 5; f++) {
    for (int k = 0; k < 3; k++) {
      ct_walker_def b = ct_default_walker_def();
      double* field = f == 0   ? &b.height
                      : f == 1 ? &b.leg_scale
                      : f == 2 ? &b.thigh_shank
                      : f == 3 ? &b.foot_scale
                               : &b.margin;
      mjModel* m;
      *field = k < 2 ? bad[f][k] : NAN;
      err[0] = '\0';
      CT_CHECK(ct_walker_check(&b, err, sizeof(err)) == CT_ERR_RANGE);
      CT_CHECK(strstr(err, fields[f]) != NULL);
      // load and text refuse it too
      err[0] = '\0';
      m = ct_walker_load(&b, err, sizeof(err));
      CT_CHECK(m == NULL);
      CT_CHECK(strstr(err, fields[f]) != NULL);
      if (m) mj_deleteModel(m);
      CT_CHECK(ct_walker_mjcf(&b, buf, sizeof(buf)) == -1);
    }
  }
  // too small a buffer
  CT_CHECK(ct_walker_mjcf(&def, buf, sizeof(buf)) == -1);
  CT_CHECK(buf[0] == '\0');
}

static void test_dimensions(void) {
  ct_walker_def def = ct_default_walker_def();
  ct_walker_dims d, c;
  double H = 1.75;
  ct_walker_dimensions(&def, &d);
  CT_CHECK_NEAR(d.thigh, 0.245 * H, 1e-12);
  CT_CHECK_NEAR(d.shank, 0.246 * H, 1e-12);
  CT_CHECK_NEAR(d.leg, 0.491 * H, 1e-12);
  // the coaches' hip-height ratio (motion layer) is the walker's thigh + shank, to the bit
  CT_CHECK(CT_WALKER_F_LEG == CT_GAIT_HT_RATIO);
  CT_CHECK_NEAR(d.foot, 0.143 * H, 1e-12);
  CT_CHECK_NEAR(d.heel_back + d.foot_forward + d.toes, d.foot, 1e-12);
  CT_CHECK_NEAR(d.hip_half_width, 0.0955 * H, 1e-12);
  CT_CHECK_NEAR(d.ankle_height, 0.039 * H, 1e-12);
  CT_CHECK_NEAR(d.standing_pelvis_z, 0.530 * H, 1e-12);
  CT_CHECK_NEAR(d.foot_width / d.foot, 0.38, 1e-12);
  CT_CHECK(d.toe_base_forward > 0 && d.toe_base_forward < d.toes);

  // leg_scale 1.1: the stance leg ~9 cm longer than the nominal one
  def.leg_scale = 1.1;
  ct_walker_dimensions(&def, &c);
  CT_CHECK_NEAR(c.standing_pelvis_z - d.standing_pelvis_z, 0.1 * 0.491 * H, 1e-12);
  CT_CHECK(c.standing_pelvis_z - d.standing_pelvis_z > 0.085);

  // thigh_shank 2: the thigh twice the shank, their sum kept
  def = ct_default_walker_def();
  def.thigh_shank = 2.0;
  ct_walker_dimensions(&def, &c);
  CT_CHECK_NEAR(c.thigh, 2.0 * c.shank, 1e-12);
  CT_CHECK_NEAR(c.thigh + c.shank, d.leg, 1e-12);

  // foot_scale: lengths only
  def = ct_default_walker_def();
  def.foot_scale = 1.5;
  ct_walker_dimensions(&def, &c);
  CT_CHECK_NEAR(c.foot, 1.5 * d.foot, 1e-12);
  CT_CHECK_NEAR(c.toes, 1.5 * d.toes, 1e-12);
  CT_CHECK_NEAR(c.foot_width, d.foot_width, 1e-12);
  CT_CHECK_NEAR(c.standing_pelvis_z, d.standing_pelvis_z, 1e-12);

  CT_CHECK(!strcmp(ct_walker_point_name(CT_POINT_HEEL), "heel"));
  CT_CHECK(!strcmp(ct_walker_point_name(CT_POINT_FOOT_BASE), "foot_base"));
  CT_CHECK(!strcmp(ct_walker_point_name(CT_POINT_TOE_BASE), "toe_base"));
  CT_CHECK(!strcmp(ct_walker_point_name(CT_POINT_TOE_TIP), "toe_tip"));
}

// ---------------------------------------------------------------- every caricature stands
static void test_variants(void) {
  static const double heights[2] = {1.0, 2.5}, scales[2] = {0.5, 2.0};
  ct_gait_pose zero;
  int nloaded = 0;
  memset(&zero, 0, sizeof(zero));
  for (int i = 0; i < 17; i++) {
    ct_walker_def def = ct_default_walker_def();
    walker w;
    if (i < 16) {
      def.height = heights[i & 1];
      def.leg_scale = scales[(i >> 1) & 1];
      def.thigh_shank = scales[(i >> 2) & 1];
      def.foot_scale = scales[(i >> 3) & 1];
    }
    if (!walker_open(&w, &def)) {
      CT_CHECK(0);
      walker_close(&w);
      continue;
    }
    nloaded++;
    CT_CHECK(w.m->nq == 7 + 2 + 2 * 7 + 2 * 2);
    CT_CHECK(w.map.lumbar_qadr >= 0 && w.map.thorax_qadr >= 0);
    CT_CHECK(w.map.shoulder_qadr[1] >= 0 && w.map.elbow_qadr[1] >= 0);
    // standing at standing_pelvis_z: the eight points on the floor, flat contacts
    pose_fk(&w, &zero, w.dims.standing_pelvis_z);
    for (int s = 0; s < 2; s++) {
      for (int k = 0; k < 4; k++) CT_CHECK_NEAR(site(&w, s, k)[2], 0.0, TOL);
      CT_CHECK_NEAR(site(&w, s, CT_POINT_TOE_TIP)[0] - site(&w, s, CT_POINT_HEEL)[0],
                    w.dims.foot, TOL);
    }
    CT_CHECK(check_contacts(&w, 0.0, 1e-9) == 4);
    walker_close(&w);
  }
  CT_CHECK(nloaded == 17);
}

// ---------------------------------------------------------------- the default model
static void test_standing(void) {
  ct_walker_def def = ct_default_walker_def();
  ct_gait_pose zero;
  walker w;
  double mass = 0;
  memset(&zero, 0, sizeof(zero));
  if (!walker_open(&w, &def)) {
    CT_CHECK(0);
    walker_close(&w);
    return;
  }

  // contact filtering: only the floor and the four soles may collide; margin = gap
  for (int g = 0; g < w.m->ngeom; g++) {
    if (g == w.map.floor_geom) {
      CT_CHECK(w.m->geom_type[g] == mjGEOM_PLANE);
      CT_CHECK(w.m->geom_contype[g] == 1 && w.m->geom_conaffinity[g] == 2);
    } else if (is_sole(&w, g)) {
      CT_CHECK(w.m->geom_type[g] == mjGEOM_BOX);
      CT_CHECK(w.m->geom_contype[g] == 2 && w.m->geom_conaffinity[g] == 1);
      CT_CHECK_NEAR(w.m->geom_margin[g], def.margin, 1e-12);
      CT_CHECK_NEAR(w.m->geom_gap[g], def.margin, 1e-12);
    } else {
      CT_CHECK(w.m->geom_contype[g] == 0 && w.m->geom_conaffinity[g] == 0);
    }
  }
  for (int b = 1; b < w.m->nbody; b++) mass += w.m->body_mass[b];
  CT_CHECK(mass > 50 && mass < 90);
  printf("default walker: nq %d, nbody %d, ngeom %d, mass %.1f kg, standing pelvis %.4f m\n",
         w.m->nq, w.m->nbody, w.m->ngeom, mass, w.dims.standing_pelvis_z);

  // flat feet on the floor: the soles touch at dist ~ 0, nothing else
  pose_fk(&w, &zero, w.dims.standing_pelvis_z);
  CT_CHECK(check_contacts(&w, 0.0, 1e-9) == 4);
  printf("standing: %d contacts\n", w.d->ncon);
  // 3 cm up: still reported (within the 5 cm margin) at dist +0.03
  pose_fk(&w, &zero, w.dims.standing_pelvis_z + 0.03);
  CT_CHECK(check_contacts(&w, 0.03, 1e-9) == 4);
  // ... but in the gap: excluded from the constraints (includemargin = margin - gap = 0)
  mj_fwdPosition(w.m, w.d);
  CT_CHECK(w.d->ncon == 16 && w.d->nefc == 0);
  for (int i = 0; i < w.d->ncon; i++) {
    CT_CHECK(w.d->contact[i].exclude == 1);
    CT_CHECK_NEAR(w.d->contact[i].includemargin, 0.0, 1e-12);
  }
  // 6 cm up: beyond the margin, none
  pose_fk(&w, &zero, w.dims.standing_pelvis_z + 0.06);
  CT_CHECK(check_contacts(&w, 0.06, 1e-9) == 0);
  CT_CHECK(w.d->ncon == 0);
  // sunk 40 cm (shanks through the floor): still only the soles, penetrating 0.4
  pose_fk(&w, &zero, w.dims.standing_pelvis_z - 0.4);
  CT_CHECK(check_contacts(&w, -0.4, 1e-9) == 4);
  // crossed legs (the feet overlap each other): no foot-foot contact
  {
    ct_gait_pose p = zero;
    p.hip_abd[0] = p.hip_abd[1] = -0.2;
    pose_fk(&w, &p, w.dims.standing_pelvis_z);
    mj_collision(w.m, w.d);
    for (int i = 0; i < w.d->ncon; i++)
      CT_CHECK(w.d->contact[i].geom1 == w.map.floor_geom ||
               w.d->contact[i].geom2 == w.map.floor_geom);
  }

  // the four points: on the floor, heel < foot_base < toe_base < toe_tip in x, under the foot
  pose_fk(&w, &zero, w.dims.standing_pelvis_z);
  for (int s = 0; s < 2; s++) {
    const mjtNum* ankle = w.d->xpos + 3 * w.map.foot_body[s];
    for (int k = 0; k < 4; k++) {
      CT_CHECK_NEAR(site(&w, s, k)[2], 0.0, TOL);
      CT_CHECK_NEAR(site(&w, s, k)[1], (s == CT_RIGHT ? -1 : 1) * w.dims.hip_half_width, TOL);
    }
    for (int k = 0; k < 3; k++) CT_CHECK(site(&w, s, k)[0] < site(&w, s, k + 1)[0]);
    CT_CHECK_NEAR(ankle[2], w.dims.ankle_height, TOL);
    CT_CHECK_NEAR(ankle[0] - site(&w, s, CT_POINT_HEEL)[0], w.dims.heel_back, TOL);
    CT_CHECK_NEAR(site(&w, s, CT_POINT_FOOT_BASE)[0] - ankle[0], w.dims.foot_forward, TOL);
    CT_CHECK(w.m->site_bodyid[w.map.site[s][CT_POINT_HEEL]] == w.map.foot_body[s]);
    CT_CHECK(w.m->site_bodyid[w.map.site[s][CT_POINT_FOOT_BASE]] == w.map.foot_body[s]);
    CT_CHECK(w.m->site_bodyid[w.map.site[s][CT_POINT_TOE_BASE]] == w.map.toes_body[s]);
    CT_CHECK(w.m->site_bodyid[w.map.site[s][CT_POINT_TOE_TIP]] == w.map.toes_body[s]);
  }
  // the root: position and a zero pose's identity orientation
  {
    ct_gait_pose p = zero;
    p.pelvis_pos[0] = 0.3;
    p.pelvis_pos[1] = -0.02;
    p.pelvis_pos[2] = 0.01;
    pose_fk(&w, &p, 0.9);
    CT_CHECK_NEAR(body(&w, "pelvis")[0], 0.3, TOL);
    CT_CHECK_NEAR(body(&w, "pelvis")[1], -0.02, TOL);
    CT_CHECK_NEAR(body(&w, "pelvis")[2], 0.91, TOL);
    CT_CHECK_NEAR(w.d->qpos[w.map.root_qadr + 3], 1.0, TOL);
  }
  walker_close(&w);
}

// ---------------------------------------------------------------- sign conventions
static void test_signs(void) {
  ct_walker_def def = ct_default_walker_def();
  ct_gait_pose zero, p;
  walker w;
  double st[2][4][3], q[2][4][3], z;
  memset(&zero, 0, sizeof(zero));
  if (!walker_open(&w, &def)) {
    CT_CHECK(0);
    walker_close(&w);
    return;
  }
  z = w.dims.standing_pelvis_z;
  pose_fk(&w, &zero, z);
  points(&w, st);

  for (int s = 0; s < 2; s++) {
    double out = s == CT_RIGHT ? -1.0 : 1.0;   // lateral direction of this side
    const char* thigh = s == CT_RIGHT ? "r_thigh" : "l_thigh";
    const char* forearm = s == CT_RIGHT ? "r_forearm" : "l_forearm";
    const char* upper_arm = s == CT_RIGHT ? "r_upper_arm" : "l_upper_arm";
    const char* hand = s == CT_RIGHT ? "r_hand" : "l_hand";
    double ankle0[3];
    mju_copy3(ankle0, w.d->xpos + 3 * w.map.foot_body[s]);

    // hip_flex > 0: the foot's four points forward
    p = zero;
    p.hip_flex[s] = 0.1;
    pose_fk(&w, &p, z);
    points(&w, q);
    for (int k = 0; k < 4; k++) CT_CHECK(q[s][k][0] > st[s][k][0] + 0.03);
    for (int k = 0; k < 4; k++) CT_CHECK_NEAR(q[1 - s][k][0], st[1 - s][k][0], TOL);

    // knee_flex > 0: the ankle back and up
    p = zero;
    p.knee_flex[s] = 0.2;
    pose_fk(&w, &p, z);
    CT_CHECK(w.d->xpos[3 * w.map.foot_body[s]] < ankle0[0] - 0.05);
    CT_CHECK(w.d->xpos[3 * w.map.foot_body[s] + 2] > ankle0[2] + 0.005);

    // ankle_flex > 0 (dorsiflexion): the toe tip up
    p = zero;
    p.ankle_flex[s] = 0.2;
    pose_fk(&w, &p, z);
    points(&w, q);
    CT_CHECK(q[s][CT_POINT_TOE_TIP][2] > 0.02);
    CT_CHECK(q[s][CT_POINT_HEEL][2] < 0.0);

    // toe_flex > 0: the toe tip up, the heel and foot_base stay
    p = zero;
    p.toe_flex[s] = 0.3;
    pose_fk(&w, &p, z);
    points(&w, q);
    CT_CHECK(q[s][CT_POINT_TOE_TIP][2] > 0.01);
    CT_CHECK_NEAR(q[s][CT_POINT_HEEL][2], 0.0, TOL);
    CT_CHECK_NEAR(q[s][CT_POINT_FOOT_BASE][2], 0.0, TOL);

    // hip_abd > 0: the foot away from the midline (right to -y, left to +y)
    p = zero;
    p.hip_abd[s] = 0.1;
    pose_fk(&w, &p, z);
    points(&w, q);
    for (int k = 0; k < 4; k++) CT_CHECK(out * (q[s][k][1] - st[s][k][1]) > 0.05);

    // hip_rot > 0: the toes outward (right toe tip to -y of its heel)
    p = zero;
    p.hip_rot[s] = 0.2;
    pose_fk(&w, &p, z);
    points(&w, q);
    CT_CHECK(out * (q[s][CT_POINT_TOE_TIP][1] - q[s][CT_POINT_HEEL][1]) > 0.03);

    // ankle_inv > 0 (inversion): the sole faces the midline, the foot's up axis tilts outward
    p = zero;
    p.ankle_inv[s] = 0.2;
    pose_fk(&w, &p, z);
    CT_CHECK(out * w.d->xmat[9 * w.map.foot_body[s] + 5] > 0.1);

    // shoulder_flex > 0: the forearm forward; elbow_flex > 0: the hand ahead of the elbow
    p = zero;
    p.shoulder_flex[s] = 0.3;
    pose_fk(&w, &p, z);
    CT_CHECK(body(&w, forearm)[0] > 0.05);
    p = zero;
    p.elbow_flex[s] = 0.5;
    pose_fk(&w, &p, z);
    CT_CHECK(w.d->geom_xpos[3 * mj_name2id(w.m, mjOBJ_GEOM, hand)] > body(&w, forearm)[0] + 0.05);

    // thorax_torsion > 0 (the encoding's rotz(-thorax)): right shoulder back, left forward
    p = zero;
    p.thorax_torsion = 0.2;
    pose_fk(&w, &p, z);
    CT_CHECK(-out * body(&w, upper_arm)[0] < -0.01);

    // pelvis_torsion > 0 (rotz(-torsion)): right hip back, toes turned to -y
    p = zero;
    p.pelvis_torsion = 0.2;
    pose_fk(&w, &p, z);
    points(&w, q);
    CT_CHECK(-out * body(&w, thigh)[0] < -0.01);
    CT_CHECK(q[s][CT_POINT_TOE_TIP][1] - q[s][CT_POINT_HEEL][1] < -0.03);
  }

  // pelvis_list > 0: the left hip up
  p = zero;
  p.pelvis_list = 0.1;
  pose_fk(&w, &p, z);
  CT_CHECK(body(&w, "l_thigh")[2] > body(&w, "r_thigh")[2] + 0.01);

  // pelvis_tilt > 0 (anterior): the head forward, the feet back (hips relative to the pelvis)
  p = zero;
  p.pelvis_tilt = 0.1;
  pose_fk(&w, &p, z);
  CT_CHECK(body(&w, "head")[0] > 0.03);
  CT_CHECK(body(&w, "r_foot")[0] < -0.03);

  // trunk_tilt > 0: the head forward, the legs unmoved; trunk_tilt = -pelvis_tilt is upright
  p = zero;
  p.trunk_tilt = 0.1;
  pose_fk(&w, &p, z);
  CT_CHECK(body(&w, "head")[0] > 0.03);
  CT_CHECK_NEAR(body(&w, "r_foot")[0], 0.0, TOL);
  p = zero;
  p.pelvis_tilt = 0.2;
  p.trunk_tilt = -0.2;
  p.thorax_torsion = 0.1;
  pose_fk(&w, &p, z);
  CT_CHECK_NEAR(w.d->geom_xpos[3 * mj_name2id(w.m, mjOBJ_GEOM, "head")], body(&w, "torso")[0],
                TOL);
  walker_close(&w);
}

// ---------------------------------------------------------------- missing names
// a copy of src with every occurrence of from replaced by to (caller frees)
static char* replace(const char* src, const char* from, const char* to) {
  size_t nf = strlen(from), nt = strlen(to), n = 0;
  const char* s;
  char *out, *o;
  for (s = strstr(src, from); s; s = strstr(s + nf, from)) n++;
  out = (char*)malloc(strlen(src) + n * (nt > nf ? nt - nf : 0) + 1);
  if (!out) return NULL;
  for (o = out, s = src;;) {
    const char* hit = strstr(s, from);
    if (!hit) break;
    memcpy(o, s, (size_t)(hit - s));
    o += hit - s;
    memcpy(o, to, nt);
    o += nt;
    s = hit + nf;
  }
  strcpy(o, s);
  return out;
}

static void test_missing(void) {
  static const char* small =
      "<mujoco><worldbody><geom name=\"floor\" type=\"plane\" size=\"1 1 .1\"/>"
      "<body name=\"pelvis\" pos=\"0 0 1\"><freejoint name=\"root\"/><geom size=\".1\"/>"
      "<body name=\"r_thigh\"><joint name=\"r_hip_flex\" axis=\"0 -1 0\"/><geom size=\".05\"/>"
      "<site name=\"r_heel\"/></body></body></worldbody></mujoco>";
  ct_walker_def def = ct_default_walker_def();
  ct_walker_map map;
  char err[4000] = "", lerr[1000] = "";
  char* text = (char*)malloc(CT_WALKER_MJCF_MAX);
  char* edited;
  mjModel* m;

  // a small model: everything but its few names is listed
  m = ct_model_from_string(small, lerr, sizeof(lerr));
  CT_CHECK(m != NULL);
  if (m) {
    CT_CHECK(ct_walker_map_init(&map, m, err, sizeof(err)) == CT_ERR_MODEL);
    CT_CHECK(strstr(err, "model has no site 'r_toe_tip'") != NULL);
    CT_CHECK(strstr(err, "model has no joint 'l_knee'") != NULL);
    CT_CHECK(strstr(err, "model has no geom 'r_foot'") != NULL);
    CT_CHECK(strstr(err, "model has no body 'l_toes'") != NULL);
    CT_CHECK(strstr(err, "'r_heel'") == NULL);
    CT_CHECK(strstr(err, "'r_hip_flex'") == NULL);
    CT_CHECK(strstr(err, "'lumbar_tilt'") == NULL);   // optional
    mj_deleteModel(m);
  }
  // a tiny error buffer stays terminated
  m = ct_model_from_string(small, lerr, sizeof(lerr));
  if (m) {
    char tiny[8];
    CT_CHECK(ct_walker_map_init(&map, m, tiny, sizeof(tiny)) == CT_ERR_MODEL);
    CT_CHECK(strlen(tiny) < sizeof(tiny));
    mj_deleteModel(m);
  }

  // the generated model without r_toe_tip: that one name, alone
  CT_CHECK(text && ct_walker_mjcf(&def, text, CT_WALKER_MJCF_MAX) > 0);
  edited = text ? replace(text, "name=\"r_toe_tip\"", "name=\"r_toe_end\"") : NULL;
  m = edited ? ct_model_from_string(edited, lerr, sizeof(lerr)) : NULL;
  CT_CHECK(m != NULL);
  if (m) {
    CT_CHECK(ct_walker_map_init(&map, m, err, sizeof(err)) == CT_ERR_MODEL);
    CT_CHECK(!strcmp(err, "model has no site 'r_toe_tip'"));
    mj_deleteModel(m);
  }
  free(edited);
  // a knee of the wrong type
  edited = text ? replace(text, "name=\"l_knee\"", "name=\"l_knee\" type=\"slide\"") : NULL;
  m = edited ? ct_model_from_string(edited, lerr, sizeof(lerr)) : NULL;
  CT_CHECK(m != NULL);
  if (m) {
    CT_CHECK(ct_walker_map_init(&map, m, err, sizeof(err)) == CT_ERR_MODEL);
    CT_CHECK(!strcmp(err, "joint 'l_knee' is not a hinge"));
    mj_deleteModel(m);
  }
  free(edited);
  free(text);
}

// ---------------------------------------------------------------- the committed model
static void test_committed(void) {
  static const char* path = CT_SOURCE_DIR "/mujoco_models/walker.xml";
  ct_walker_def def = ct_default_walker_def();
  const char* env = getenv("CT_WRITE_MODELS");
  char err[1000] = "";
  char* text = (char*)malloc(CT_WALKER_MJCF_MAX);
  char* file = (char*)malloc(CT_WALKER_MJCF_MAX + 1);
  int n = text ? ct_walker_mjcf(&def, text, CT_WALKER_MJCF_MAX) : -1;
  size_t nf = 0;
  FILE* fp;
  mjModel* m;

  if (env && !strcmp(env, "1")) {
    CT_CHECK(ct_walker_write_mjcf(&def, path, err, sizeof(err)) == CT_OK);
    printf("wrote %s\n", path);
  }
  CT_CHECK(n > 0 && n < CT_WALKER_MJCF_MAX);
  fp = fopen(path, "rb");
  CT_CHECK(fp != NULL);
  if (fp && file) {
    nf = fread(file, 1, CT_WALKER_MJCF_MAX + 1, fp);
    fclose(fp);
  } else if (fp) {
    fclose(fp);
  }
  CT_CHECK((long)nf == (long)n);
  CT_CHECK(n > 0 && nf == (size_t)n && !memcmp(file, text, nf));
  if (nf != (size_t)n || (n > 0 && memcmp(file, text, nf)))
    fprintf(stderr, "%s differs from ct_walker_mjcf(default): regenerate with "
                    "CT_WRITE_MODELS=1 <build>/tests/test_walker\n", path);
  m = ct_model_from_file(path, err, sizeof(err));
  CT_CHECK(m != NULL);
  if (m) mj_deleteModel(m);
  free(text);
  free(file);
}

int main(void) {
  test_check();
  test_dimensions();
  test_variants();
  test_standing();
  test_signs();
  test_missing();
  test_committed();
  return ct_test_finish("test_walker");
}
