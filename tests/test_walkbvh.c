// test_walkbvh.c: the walker's skeleton as BVH (ct_walkbvh.h, docs/export.md): the hierarchy
// (a joint per body, named after it, depth-first, the root's six channels, three rotation
// channels elsewhere, the documented channel orders of the hip, knee, ankle and trunk); the
// axis mapping: each hinge alone at +0.5 rad, then every joint at once with the root turned
// and moved, written as text, read back with ct_bvh and composed by its forward kinematics,
// gives MuJoCo's body frames and origins of every body (file axes X = y, Y = z, Z = x); the
// End Sites (the toe tips, the top of the head, the hands); the standing walker's soles on
// Y = 0; a root turned past 180 deg stays continuous; a model BVH cannot hold is refused
// naming the body or joint.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/export/ct_export.h"
#include "ct/kin/ct_model.h"
#include "ct/motion/ct_bvhwrite.h"
#include "ct/walk/ct_walkbvh.h"
#include "ct/walk/ct_walker.h"
#include "ct_test.h"

// the read-back of one qpos against MuJoCo's frames: the largest rotation-matrix element and
// origin (m) differences over every body
static void compare_frame(const mjModel* m, mjData* d, const mjtNum* qpos, double* wr,
                          double* wp) {
  ct_bvh out, back;
  char err[1024], *text;
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  *wr = *wp = 1e9;
  if (ct_export_walker(m, qpos, 1, 100, &out, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "%s\n", err);
    CT_CHECK(0);
    return;
  }
  text = ct_bvh_format(&out, NULL);
  CT_CHECK(text && ct_bvh_parse(&back, text, "walker.bvh", err, (int)sizeof(err)) == CT_OK);
  free(text);
  ct_bvh_free(&out);
  if (!back.data) return;
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  ct_bvh_global(&back, 0, CT_BVH_SLERP, R, p);
  *wr = *wp = 0;
  for (int j = 0; j < back.njoint; j++) {
    int b = mj_name2id(m, mjOBJ_BODY, back.joint[j].name);
    double x[3];
    CT_CHECK(b > 0);
    if (b <= 0) continue;
    ct_walkbvh_to_file(d->xpos + 3 * b, x);
    for (int i = 0; i < 3; i++) *wp = fmax(*wp, fabs(p[j][i] - x[i]));
    // R_file = P xmat P^T: element (P a, P c) = xmat (a, c)
    {
      static const int fa[3] = {2, 0, 1};
      for (int a = 0; a < 3; a++)
        for (int c = 0; c < 3; c++)
          *wr = fmax(*wr, fabs(R[j][3 * fa[a] + fa[c]] - d->xmat[9 * b + 3 * a + c]));
    }
  }
  ct_bvh_free(&back);
}

static const char* channels_of(const ct_walkbvh* wb, const char* name, char* out) {
  static const char* const c[6] = {"Xp", "Yp", "Zp", "X", "Y", "Z"};
  int j = ct_bvh_find(&wb->bvh, name);
  out[0] = 0;
  if (j < 0) return out;
  for (int k = 0; k < wb->bvh.joint[j].nchannel; k++) strcat(out, c[wb->bvh.joint[j].channel[k]]);
  return out;
}

static void test_hierarchy(const mjModel* m) {
  static ct_walkbvh wb;
  char err[512], ch[64];
  CT_CHECK(ct_walkbvh_init(&wb, m, err, (int)sizeof(err)) == CT_OK);
  CT_CHECK(wb.bvh.njoint == m->nbody - 1);
  CT_CHECK(!strcmp(wb.bvh.joint[0].name, "pelvis") && wb.bvh.joint[0].parent == -1);
  CT_CHECK(wb.bvh.nchannel == 6 + 3 * (m->nbody - 2));
  // the documented orders: root Y Z X after the positions, hip flex (-y: X) abd (x: Z) rot
  // (z: Y), knee X then the unused Y Z, ankle flex X inv Z then Y, trunk lumbar X torsion Y
  CT_CHECK(!strcmp(channels_of(&wb, "pelvis", ch), "XpYpZpYZX"));
  CT_CHECK(!strcmp(channels_of(&wb, "r_thigh", ch), "XZY"));
  CT_CHECK(!strcmp(channels_of(&wb, "l_thigh", ch), "XZY"));
  CT_CHECK(!strcmp(channels_of(&wb, "r_shank", ch), "XYZ"));
  CT_CHECK(!strcmp(channels_of(&wb, "r_foot", ch), "XZY"));
  CT_CHECK(!strcmp(channels_of(&wb, "r_toes", ch), "XYZ"));
  CT_CHECK(!strcmp(channels_of(&wb, "torso", ch), "XYZ"));
  CT_CHECK(!strcmp(channels_of(&wb, "head", ch), "XYZ"));
  // the signs: r_hip_flex about -y gives Xrotation = -q, r_hip_abd about -x Zrotation = -q,
  // l_hip_abd about +x +q, the knee about +y +q
  {
    int j = ct_bvh_find(&wb.bvh, "r_thigh"), l = ct_bvh_find(&wb.bvh, "l_thigh");
    int k = ct_bvh_find(&wb.bvh, "r_shank");
    CT_CHECK(wb.sign[j][0] == -1 && wb.sign[j][1] == -1 && wb.sign[j][2] == -1);
    CT_CHECK(wb.sign[l][0] == -1 && wb.sign[l][1] == 1 && wb.sign[l][2] == 1);
    CT_CHECK(wb.sign[k][0] == 1 && wb.qadr[k][1] == -1 && wb.qadr[k][2] == -1);
  }
  // End Sites: the toe tips, the head's top (H), the hands' ends; none where there are children
  {
    int t = ct_bvh_find(&wb.bvh, "r_toes"), h = ct_bvh_find(&wb.bvh, "head");
    int f = ct_bvh_find(&wb.bvh, "l_forearm"), s = ct_bvh_find(&wb.bvh, "r_shank");
    int site = mj_name2id(m, mjOBJ_SITE, "r_toe_tip");
    double e[3];
    ct_walkbvh_to_file(m->site_pos + 3 * site, e);
    CT_CHECK(wb.bvh.joint[t].has_end && fabs(wb.bvh.joint[t].end[2] - e[2]) < 1e-12 &&
             fabs(wb.bvh.joint[t].end[1] - e[1]) < 1e-12);
    CT_CHECK(wb.bvh.joint[h].has_end && fabs(wb.bvh.joint[h].end[1] - 0.13 * 1.75 - 0.052 * 1.75) < 1e-9);
    CT_CHECK(wb.bvh.joint[f].has_end && fabs(wb.bvh.joint[f].end[1] + 0.42) < 1e-9);
    CT_CHECK(!wb.bvh.joint[s].has_end);
  }
}

static void test_axes(const mjModel* m) {
  mjData* d = mj_makeData(m);
  mjtNum* q = (mjtNum*)malloc((size_t)m->nq * sizeof(mjtNum));
  double wr, wp, worst_r = 0, worst_p = 0;
  // each hinge alone at +0.5 rad
  for (int j = 0; j < m->njnt; j++) {
    if (m->jnt_type[j] != mjJNT_HINGE) continue;
    mju_copy(q, m->qpos0, m->nq);
    q[m->jnt_qposadr[j]] = 0.5;
    compare_frame(m, d, q, &wr, &wp);
    if (wr > 1e-7 || wp > 1e-7)
      fprintf(stderr, "joint %s: rotation %.3g, origin %.3g m\n", m->names + m->name_jntadr[j], wr, wp);
    worst_r = fmax(worst_r, wr);
    worst_p = fmax(worst_p, wp);
  }
  // every joint at once, the root moved and turned about all three axes
  srand(3);
  for (int n = 0; n < 20; n++) {
    mjtNum axis[3] = {0.3, -0.5, 0.8};
    mju_copy(q, m->qpos0, m->nq);
    for (int j = 0; j < m->njnt; j++)
      if (m->jnt_type[j] == mjJNT_HINGE) q[m->jnt_qposadr[j]] = (rand() / (double)RAND_MAX - 0.5) * 2;
    q[0] = 0.3 * n;
    q[1] = -0.1;
    q[2] = 0.9;
    mju_normalize3(axis);
    mju_axisAngle2Quat(q + 3, axis, 0.4 * n - 3);
    compare_frame(m, d, q, &wr, &wp);
    worst_r = fmax(worst_r, wr);
    worst_p = fmax(worst_p, wp);
  }
  printf("walker BVH read back against MuJoCo: rotations to %.3g, origins to %.3g m\n", worst_r,
         worst_p);
  CT_CHECK(worst_r < 1e-7 && worst_p < 1e-7);  // the text's 1e-8 digits
  mj_deleteData(d);
  free(q);
}

// standing (frame 0): the root at the standing height on Y, the heels (read back: the foot's
// frame and the site's offset) on Y = 0; a root turning through 180 deg: continuous angles
static void test_floor_and_turn(const mjModel* m, const ct_walker_def* def) {
  ct_walker_dims dims;
  ct_bvh out, back;
  char err[512], *text;
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  mjtNum* q = (mjtNum*)malloc(40 * (size_t)m->nq * sizeof(mjtNum));
  ct_walker_dimensions(def, &dims);
  for (int k = 0; k < 40; k++) {
    mjtNum z[3] = {0, 0, 1};
    mju_copy(q + k * m->nq, m->qpos0, m->nq);
    mju_axisAngle2Quat(q + k * m->nq + 3, z, 0.1 * k);  // 0 to 3.9 rad
  }
  CT_CHECK(ct_export_walker(m, q, 40, 100, &out, err, (int)sizeof(err)) == CT_OK);
  free(q);
  if (!out.data) return;
  {
    int ok = 1;
    CT_CHECK(fabs(out.data[1] - dims.standing_pelvis_z) < 1e-12);
    for (int k = 0; k < 40; k++) ok &= fabs(out.data[k * out.nchannel + 3] - 0.1 * k) < 1e-9;
    CT_CHECK(ok);  // the heading (Yrotation) past pi without a jump
  }
  text = ct_bvh_format(&out, NULL);
  ct_bvh_free(&out);
  CT_CHECK(text && ct_bvh_parse(&back, text, "standing.bvh", err, (int)sizeof(err)) == CT_OK);
  free(text);
  if (!back.data) return;
  ct_bvh_global(&back, 0, CT_BVH_SLERP, R, p);
  for (int s = 0; s < 2; s++) {
    int j = ct_bvh_find(&back, s ? "l_foot" : "r_foot");
    int site = mj_name2id(m, mjOBJ_SITE, s ? "l_heel" : "r_heel");
    double o[3], y;
    ct_walkbvh_to_file(m->site_pos + 3 * site, o);
    y = p[j][1] + R[j][3] * o[0] + R[j][4] * o[1] + R[j][5] * o[2];
    CT_CHECK(fabs(y) < 1e-8);
  }
  ct_bvh_free(&back);
}

static void test_refused(void) {
  static const char* const models[][2] = {
      {"<mujoco><worldbody><body name='a'><freejoint/><geom size='.1'/>"
       "<body name='b' quat='0.7071 0.7071 0 0'><joint type='hinge' axis='1 0 0'/>"
       "<geom size='.1'/></body></body></worldbody></mujoco>", "body 'b' is rotated"},
      {"<mujoco><worldbody><body name='a'><freejoint/><geom size='.1'/>"
       "<body name='b'><joint name='s' type='slide'/><geom size='.1'/></body></body>"
       "</worldbody></mujoco>", "joint 's' of body 'b': a slide joint"},
      {"<mujoco><worldbody><body name='a'><freejoint/><geom size='.1'/>"
       "<body name='b'><joint name='h' type='hinge' axis='1 1 0'/><geom size='.1'/></body>"
       "</body></worldbody></mujoco>", "joint 'h' of body 'b': the axis is not one"},
      {"<mujoco><worldbody><body name='a'><freejoint/><geom size='.1'/>"
       "<body name='b'><joint type='hinge' axis='1 0 0'/><joint name='h2' type='hinge' "
       "axis='-1 0 0'/><geom size='.1'/></body></body></worldbody></mujoco>",
       "joint 'h2' of body 'b': a second hinge"},
      {"<mujoco><worldbody><body name='a'><geom size='.1'/></body></worldbody></mujoco>",
       "body 'a': the root body has no free joint"},
  };
  for (int i = 0; i < (int)(sizeof(models) / sizeof(models[0])); i++) {
    char err[1024] = "";
    static ct_walkbvh wb;
    mjModel* m = ct_model_from_string(models[i][0], err, (int)sizeof(err));
    CT_CHECK(m != NULL);
    if (!m) {
      fprintf(stderr, "model %d: %s\n", i, err);
      continue;
    }
    CT_CHECK(ct_walkbvh_init(&wb, m, err, (int)sizeof(err)) == CT_ERR_MODEL);
    if (!strstr(err, models[i][1])) {
      fprintf(stderr, "model %d: '%s', expected '%s'\n", i, err, models[i][1]);
      CT_CHECK(0);
    }
    mj_deleteModel(m);
  }
}

int main(void) {
  ct_walker_def def = ct_default_walker_def();
  char err[1024];
  mjModel* m;
  def.leg_scale = 1.1;  // a caricature: the offsets follow the model
  def.foot_scale = 1.2;
  m = ct_walker_load(&def, err, (int)sizeof(err));
  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return ct_test_finish("test_walkbvh");
  }
  test_hierarchy(m);
  test_axes(m);
  test_floor_and_turn(m, &def);
  test_refused();
  mj_deleteModel(m);
  return ct_test_finish("test_walkbvh");
}
