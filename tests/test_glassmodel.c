// test_glassmodel.c: the glass-holding arm's model and names (ct_glassmodel.h, docs/glass.md):
// the seven joint names in dof order, hinges about their documented axes; the dimensions at
// q = 0 (shoulder at 1.4 m, upper arm down, forearm along +x, the glass 0.08 + 0.035 m beyond
// the wrist, its cylinder's size) for the default and a non-default arm, and under an elbow
// and a pronation turn; the MJCF writer's errors (arguments, lengths, buffer size to the
// byte); the map's ids and its errors naming the missing site, body or hinge; the map found
// by name in a model where the arm is not first.
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/glass/ct_glassmodel.h"
#include "ct/kin/ct_model.h"
#include "ct_test.h"

static const char* const expected_names[CT_GLASS_NJOINT] = {
    "shoulder_flex", "shoulder_abd", "shoulder_rot", "elbow",
    "pronation",     "wrist_flex",   "wrist_dev"};
// the axes of docs/glass.md, in the body frames (= world at q = 0)
static const double expected_axis[CT_GLASS_NJOINT][3] = {
    {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

static double dist3(const mjtNum* a, const double* b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

static void test_names(void) {
  CT_CHECK(CT_GLASS_NJOINT == 7);
  for (int j = 0; j < CT_GLASS_NJOINT; j++) {
    CT_CHECK(ct_glass_joint_names[j] != NULL);
    if (!ct_glass_joint_names[j]) continue;
    CT_CHECK(strcmp(ct_glass_joint_names[j], expected_names[j]) == 0);
    for (int k = 0; k < j; k++) CT_CHECK(strcmp(ct_glass_joint_names[j], ct_glass_joint_names[k]));
  }
}

static void test_defaults(void) {
  ct_glass_arm_def d = ct_default_glass_arm_def();
  CT_CHECK(d.upper_arm == 0.30 && d.forearm == 0.26 && d.hand == 0.08);
  CT_CHECK(d.glass_radius == 0.035 && d.glass_height == 0.12);
}

// the structure of an arm of def at q = 0, and under an elbow turn and a pronation turn
static void check_arm(const ct_glass_arm_def* def) {
  char err[1024] = "";
  mjModel* m = ct_glass_load(def, err, (int)sizeof(err));
  mjData* d;
  ct_glass_map map;
  const double L1 = def->upper_arm, L2 = def->forearm, L3 = def->hand, r = def->glass_radius;
  CT_CHECK(m != NULL);
  if (!m) {
    fprintf(stderr, "%s\n", err);
    return;
  }
  d = mj_makeData(m);
  // joints: the names in dof order, hinges about the documented axes, no limits
  CT_CHECK(m->njnt == CT_GLASS_NJOINT);
  for (int j = 0; j < m->njnt && j < CT_GLASS_NJOINT; j++) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    CT_CHECK(name && !strcmp(name, expected_names[j]));
    CT_CHECK(m->jnt_type[j] == mjJNT_HINGE && m->jnt_qposadr[j] == j && m->jnt_dofadr[j] == j);
    CT_CHECK(dist3(m->jnt_axis + 3 * j, expected_axis[j]) < 1e-12);
    CT_CHECK(m->jnt_limited[j] == 0);
  }
  // kinematic only: no geom collides
  for (int g = 0; g < m->ngeom; g++) CT_CHECK(m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0);
  CT_CHECK(ct_glass_map_init(&map, m, err, (int)sizeof(err)) == CT_OK);
  // the map: the site "glass", the body "hand", the seven qpos addresses, a 7-dof chain
  CT_CHECK(map.site == mj_name2id(m, mjOBJ_SITE, "glass") && map.site >= 0);
  CT_CHECK(map.hand_body == mj_name2id(m, mjOBJ_BODY, "hand") && map.hand_body >= 0);
  CT_CHECK(map.chain.ndof == CT_GLASS_NJOINT);
  for (int j = 0; j < CT_GLASS_NJOINT; j++) CT_CHECK(map.qadr[j] == j && map.chain.dof[j] == j);

  // q = 0: shoulder at (0, 0, 1.4), elbow L1 below, wrist L2 forward, glass L3 + r beyond
  mj_kinematics(m, d);
  {
    const double shoulder[3] = {0, 0, 1.4}, elbow[3] = {0, 0, 1.4 - L1};
    const double wrist[3] = {L2, 0, 1.4 - L1}, glass[3] = {L2 + L3 + r, 0, 1.4 - L1};
    const int b_ua = mj_name2id(m, mjOBJ_BODY, "upper_arm");
    const int b_fa = mj_name2id(m, mjOBJ_BODY, "forearm");
    const int b_glass = mj_name2id(m, mjOBJ_BODY, "glass");
    CT_CHECK(b_ua >= 0 && b_fa >= 0 && b_glass >= 0);
    CT_CHECK(dist3(d->xpos + 3 * b_ua, shoulder) < 1e-12);
    CT_CHECK(dist3(d->xpos + 3 * b_fa, elbow) < 1e-12);
    CT_CHECK(dist3(d->xpos + 3 * map.hand_body, wrist) < 1e-12);
    CT_CHECK(dist3(d->site_xpos + 3 * map.site, glass) < 1e-12);
    // the glass: one cylinder of the body "glass", radius r, half height h / 2
    for (int g = 0; g < m->ngeom; g++)
      if (m->geom_bodyid[g] == b_glass) {
        CT_CHECK(m->geom_type[g] == mjGEOM_CYLINDER);
        CT_CHECK_NEAR(m->geom_size[3 * g], r, 1e-12);
        CT_CHECK_NEAR(m->geom_size[3 * g + 1], 0.5 * def->glass_height, 1e-12);
      }
    CT_CHECK(m->body_geomnum[b_glass] == 1);
  }
  // an elbow turn by 0.5 rad about y swings the wrist on a circle of radius L2 in the x-z
  // plane; the shoulder's joints do not move the shoulder
  {
    const double a = 0.5;
    const double wrist[3] = {L2 * cos(a), 0, 1.4 - L1 - L2 * sin(a)};
    const double glass[3] = {(L2 + L3 + r) * cos(a), 0, 1.4 - L1 - (L2 + L3 + r) * sin(a)};
    d->qpos[3] = a;
    mj_kinematics(m, d);
    CT_CHECK(dist3(d->xpos + 3 * map.hand_body, wrist) < 1e-12);
    CT_CHECK(dist3(d->site_xpos + 3 * map.site, glass) < 1e-12);
  }
  // pronation turns about the forearm's axis: the wrist and the glass's centre stay on it,
  // the glass's axis (the site's z) tilts by the angle about x
  {
    const double a = 0.7, wrist[3] = {L2, 0, 1.4 - L1}, glass[3] = {L2 + L3 + r, 0, 1.4 - L1};
    mju_zero(d->qpos, m->nq);
    d->qpos[4] = a;
    mj_kinematics(m, d);
    CT_CHECK(dist3(d->xpos + 3 * map.hand_body, wrist) < 1e-12);
    CT_CHECK(dist3(d->site_xpos + 3 * map.site, glass) < 1e-12);
    // z column of the site frame: Rx(a) e_z = (0, -sin a, cos a)
    CT_CHECK_NEAR(d->site_xmat[9 * map.site + 2], 0.0, 1e-12);
    CT_CHECK_NEAR(d->site_xmat[9 * map.site + 5], -sin(a), 1e-12);
    CT_CHECK_NEAR(d->site_xmat[9 * map.site + 8], cos(a), 1e-12);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

static void test_dimensions(void) {
  ct_glass_arm_def def = ct_default_glass_arm_def();
  check_arm(&def);
  def.upper_arm = 0.41;
  def.forearm = 0.33;
  def.hand = 0.11;
  def.glass_radius = 0.05;
  def.glass_height = 0.2;
  check_arm(&def);
}

static void test_xml_errors(void) {
  ct_glass_arm_def def = ct_default_glass_arm_def();
  static char buf[8192];
  char err[512];
  int n;
  CT_CHECK(ct_glass_xml(NULL, buf, (int)sizeof(buf)) == CT_ERR_ARG);
  CT_CHECK(ct_glass_xml(&def, NULL, (int)sizeof(buf)) == CT_ERR_ARG);
  CT_CHECK(ct_glass_xml(&def, buf, 0) == CT_ERR_ARG);
  // every length must be positive and finite
  for (int field = 0; field < 5; field++)
    for (int v = 0; v < 4; v++) {
      const double bad[4] = {0.0, -0.1, NAN, INFINITY};
      ct_glass_arm_def b = def;
      double* f[5] = {&b.upper_arm, &b.forearm, &b.hand, &b.glass_radius, &b.glass_height};
      *f[field] = bad[v];
      CT_CHECK(ct_glass_xml(&b, buf, (int)sizeof(buf)) == CT_ERR_RANGE);
      err[0] = 0;
      CT_CHECK(ct_glass_load(&b, err, (int)sizeof(err)) == NULL);
      CT_CHECK(strstr(err, "glass arm") != NULL && strstr(err, ct_strerror(CT_ERR_RANGE)));
    }
  // the buffer: the text and its NUL exactly fit, one byte less is CT_ERR_SIZE
  CT_CHECK(ct_glass_xml(&def, buf, (int)sizeof(buf)) == CT_OK);
  n = (int)strlen(buf);
  CT_CHECK(n > 100 && strstr(buf, "<mujoco") == buf);
  CT_CHECK(ct_glass_xml(&def, buf, n + 1) == CT_OK);
  CT_CHECK((int)strlen(buf) == n);
  CT_CHECK(ct_glass_xml(&def, buf, n) == CT_ERR_SIZE);
  CT_CHECK(ct_glass_xml(&def, buf, 64) == CT_ERR_SIZE);
}

// the arm's text with `from` replaced by `to` (once), compiled
static mjModel* edited(const char* from, const char* to) {
  static char xml[8192], out[9000];
  char err[1024] = "";
  ct_glass_arm_def def = ct_default_glass_arm_def();
  const char* p;
  mjModel* m;
  if (ct_glass_xml(&def, xml, (int)sizeof(xml)) != CT_OK || !(p = strstr(xml, from))) return NULL;
  snprintf(out, sizeof(out), "%.*s%s%s", (int)(p - xml), xml, to, p + strlen(from));
  m = ct_model_from_string(out, err, (int)sizeof(err));
  if (!m) fprintf(stderr, "edited model: %s\n", err);
  return m;
}

static void expect_map_error(const char* from, const char* to, const char* says) {
  char err[512] = "";
  ct_glass_map map;
  mjModel* m = edited(from, to);
  CT_CHECK(m != NULL);
  if (!m) return;
  CT_CHECK(ct_glass_map_init(&map, m, err, (int)sizeof(err)) == CT_ERR_MODEL);
  if (!strstr(err, says)) {
    fprintf(stderr, "map error '%s' lacks '%s'\n", err, says);
    CT_CHECK(0);
  }
  mj_deleteModel(m);
}

static void test_map(void) {
  char err[512] = "";
  ct_glass_map map;
  mjModel* m;
  CT_CHECK(ct_glass_map_init(NULL, NULL, err, (int)sizeof(err)) == CT_ERR_ARG);
  CT_CHECK(ct_glass_map_init(&map, NULL, err, (int)sizeof(err)) == CT_ERR_ARG);
  expect_map_error("<site name=\"glass\"", "<site name=\"cup\"", "site 'glass'");
  expect_map_error("<body name=\"hand\"", "<body name=\"palm\"", "body 'hand'");
  expect_map_error("<joint name=\"wrist_dev\"", "<joint name=\"wrist_yaw\"", "'wrist_dev'");
  expect_map_error("<joint name=\"shoulder_flex\"", "<joint name=\"flex\"", "'shoulder_flex'");
  expect_map_error("<joint name=\"elbow\"", "<joint name=\"elbow\" type=\"slide\"",
                   "hinge 'elbow'");
  // the arm under a free base: found by name, its addresses after the base's
  {
    static char xml[8192], out[9000];
    ct_glass_arm_def def = ct_default_glass_arm_def();
    const char *p, *q;
    ct_glass_xml(&def, xml, (int)sizeof(xml));
    p = strstr(xml, "    <body name=\"upper_arm\"");
    q = strstr(xml, "  </worldbody>");
    CT_CHECK(p && q);
    if (!p || !q) return;
    snprintf(out, sizeof(out),
             "%.*s<body name=\"base\"><joint name=\"root\" type=\"free\"/>"
             "<geom type=\"sphere\" size=\"0.1\"/>\n%.*s</body>\n%s",
             (int)(p - xml), xml, (int)(q - p), p, q);
    m = ct_model_from_string(out, err, (int)sizeof(err));
    CT_CHECK(m != NULL);
    if (!m) {
      fprintf(stderr, "%s\n", err);
      return;
    }
    CT_CHECK(m->nq == 14 && m->nv == 13);
    CT_CHECK(ct_glass_map_init(&map, m, err, (int)sizeof(err)) == CT_OK);
    for (int j = 0; j < CT_GLASS_NJOINT; j++) CT_CHECK(map.qadr[j] == 7 + j && map.chain.dof[j] == 6 + j);
    CT_CHECK(map.chain.ndof == CT_GLASS_NJOINT);
    mj_deleteModel(m);
  }
}

int main(void) {
  test_names();
  test_defaults();
  test_dimensions();
  test_xml_errors();
  test_map();
  return ct_test_finish("test_glassmodel");
}
