// ct_walker.c: the generated full-body walker (MJCF text) and its dimensions. The lookup of its
// names and the mapping of a ct_gait_pose onto its qpos: ct_walkermap.c. See docs/walker.md.
#include "ct/walk/ct_walker.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/kin/ct_model.h"
#include "ct/walk/ct_anthro.h"

// ---------------------------------------------------------------- mjData's size
// at most 16 contacts (4 per sole box on the floor plane, the only pair that collides), so at
// most 84 constraint rows (16 x 4 pyramidal rows + the 20 limited hinges at a limit); 2798
// stack doubles are the most mj_fwdPosition .. mj_fwdConstraint used in that worst case
// (measured: docs/benchmark.md): room for twice, 1.5 x and 7 x that
#define WALKER_NCONMAX 32
#define WALKER_NJMAX 128
#define WALKER_NSTACK 20000

// ---------------------------------------------------------------- proportions
// the fractions of the body height H: CT_WALKER_F_* (ct_walker.h)

// the foot, as fractions of its length L (heel to toe tip): heel | ankle | toe joint | tip
#define L_HEEL CT_WALKER_L_HEEL
#define L_FORWARD CT_WALKER_L_FORWARD
#define L_TOES CT_WALKER_L_TOES
#define L_WIDTH 0.38           // foot width
#define A_TOE 0.30             // toe joint above the sole, fraction of the ankle height
#define T_BASE 0.15            // toe_base ahead of the toe joint, fraction of the toe length

// radii of the visual capsules and spheres, fractions of H
#define R_PELVIS 0.05
#define R_TORSO 0.07
#define R_SHOULDERS 0.035
#define R_NECK 0.025
#define R_HEAD 0.065
#define R_UPPER_ARM 0.025
#define R_FOREARM 0.02
#define R_HAND 0.02
#define R_THIGH 0.04
#define R_SHANK 0.028

// joint ranges, degrees (docs/walker.md gives the norms they come from)
#define HIP_FLEX_LO -30.0
#define HIP_FLEX_HI 120.0
#define HIP_ABD_LO -30.0
#define HIP_ABD_HI 45.0
#define HIP_ROT_LO -45.0
#define HIP_ROT_HI 45.0
#define KNEE_LO 0.0
#define KNEE_HI 150.0
#define ANKLE_FLEX_LO -50.0
#define ANKLE_FLEX_HI 30.0
#define ANKLE_INV_LO -15.0
#define ANKLE_INV_HI 35.0
#define TOE_LO -45.0
#define TOE_HI 70.0
#define LUMBAR_LO -25.0
#define LUMBAR_HI 80.0
#define THORAX_LO -45.0
#define THORAX_HI 45.0
#define SHOULDER_LO -60.0
#define SHOULDER_HI 180.0
#define ELBOW_LO 0.0
#define ELBOW_HI 150.0

#define DENSITY 1000.0         // kg/m^3, every geom; unused: each body's inertial is given
                               // (ct_anthro.h), but a geom keeps a density for MuJoCo

// ---------------------------------------------------------------- the leg joints
#define SHORT_(id, name) name,
#define RIGHT_(id, name) "r_" name,
#define LEFT_(id, name) "l_" name,
const char* const ct_walker_leg_joint_short[CT_LEG_NJOINT] = {CT_LEG_JOINT_LIST(SHORT_)};
const char* const ct_walker_leg_joint_names[2][CT_LEG_NJOINT] = {
    {CT_LEG_JOINT_LIST(RIGHT_)}, {CT_LEG_JOINT_LIST(LEFT_)}};
#undef SHORT_
#undef RIGHT_
#undef LEFT_

// ---------------------------------------------------------------- definition
const char* const ct_walker_body_names[] = {CT_WALKER_BODY_LIST(CT_ENUM_NAME) NULL};

#define WALKER_ROW_(...) CT_OPT_ROW(ct_walker_def, __VA_ARGS__)
const ct_opt ct_walker_options[] = {
    CT_WALKER_OPTIONS(WALKER_ROW_)
    CT_OPT_DOC_ROW("segments", NULL, "m",
                   "object: the segment lengths used (thigh, shank, heel_back, foot_forward, toes, "
                   "ankle_height, hip_half_width, torso, shoulder_half_width, upper_arm, forearm); "
                   "written for body \"clip\", recomputed from the clip when read")};
const int ct_walker_noptions = CT_OPT_COUNT(ct_walker_options);
#undef WALKER_ROW_

#define SEGMENT_KEY_(m, key, doc) key,
const char* const ct_walker_segment_keys[CT_WALKER_NSEGMENTS] = {
    CT_WALKER_SEGMENT_LIST(SEGMENT_KEY_)};
#undef SEGMENT_KEY_
_Static_assert(sizeof(ct_walker_segments) == CT_WALKER_NSEGMENTS * sizeof(double),
               "ct_walker_segments: CT_WALKER_NSEGMENTS doubles");

double* ct_walker_segment_array(ct_walker_segments* s) { return &s->thigh; }
const double* ct_walker_segment_carray(const ct_walker_segments* s) { return &s->thigh; }

int ct_walker_segments_given(const ct_walker_segments* s) {
  const double* a = ct_walker_segment_carray(s);
  for (int i = 0; i < CT_WALKER_NSEGMENTS; i++)
    if (a[i] != 0.0) return 1;
  return 0;
}

ct_walker_def ct_walker_nominal_def(const ct_walker_def* def) {
  ct_walker_def nom = ct_default_walker_def();
  nom.height = def->height;
  nom.margin = def->margin;
  nom.body = def->body;
  nom.segments = def->segments;
  return nom;
}

ct_walker_def ct_default_walker_def(void) {
  ct_walker_def d;
  memset(&d, 0, sizeof(d));
  d.thigh_shank = CT_WALKER_F_THIGH / CT_WALKER_F_SHANK;
  ct_opt_defaults(ct_walker_options, ct_walker_noptions, &d);
  return d;
}

ct_status ct_walker_check(const ct_walker_def* def, char* err, int err_sz) {
  if (!def) {
    if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "walker: no definition given");
    return CT_ERR_ARG;
  }
  // the first option out of its range names the error (the list of ct_walker.h)
  if (!ct_opt_check(ct_walker_options, ct_walker_noptions, def, "walker", err, err_sz))
    return CT_ERR_RANGE;
  for (int i = 0; i < CT_WALKER_NSEGMENTS; i++) {
    double v = ct_walker_segment_carray(&def->segments)[i];
    if (!(v >= 0 && v <= CT_WALKER_SEGMENT_MAX)) {
      if (err && err_sz > 0)
        snprintf(err, (size_t)err_sz, "walker.segments.%s: %g m is not in [0, %g]",
                 ct_walker_segment_keys[i], v, CT_WALKER_SEGMENT_MAX);
      return CT_ERR_RANGE;
    }
  }
  return CT_OK;
}

// a segment given, or its default
static double given_or(double v, double dflt) { return v > 0 ? v : dflt; }

// the legs and feet of explicit segments: the caricatures as changes of that body (leg_scale
// scales thigh and shank; thigh_shank, as a multiple of the nominal ratio, changes their ratio
// with their sum kept; foot_scale scales the foot's lengths, not its width or heights)
static void explicit_legs(const ct_walker_def* def, ct_walker_dims* dims) {
  const ct_walker_segments* s = &def->segments;
  double H = def->height, fs = def->foot_scale;
  double t = given_or(s->thigh, CT_WALKER_F_THIGH * H), sh = given_or(s->shank, CT_WALKER_F_SHANK * H);
  double k = def->thigh_shank / (CT_WALKER_F_THIGH / CT_WALKER_F_SHANK);
  double fwd = given_or(s->foot_forward, L_FORWARD * CT_WALKER_F_FOOT * H);
  double toes = given_or(s->toes, L_TOES * CT_WALKER_F_FOOT * H);
  double heel = given_or(s->heel_back, L_HEEL / (L_FORWARD + L_TOES) * (fwd + toes));
  if (k == 1.0) {
    dims->thigh = t * def->leg_scale;
    dims->shank = sh * def->leg_scale;
  } else {
    double r = k * t / sh, leg = (t + sh) * def->leg_scale;
    dims->thigh = leg * r / (1.0 + r);
    dims->shank = leg / (1.0 + r);
  }
  dims->leg = dims->thigh + dims->shank;
  dims->heel_back = heel * fs;
  dims->foot_forward = fwd * fs;
  dims->toes = toes * fs;
  dims->foot = dims->heel_back + dims->foot_forward + dims->toes;
  dims->toe_base_forward = T_BASE * dims->toes;
  dims->foot_width = L_WIDTH * (heel + fwd + toes);
  dims->ankle_height = given_or(s->ankle_height, CT_WALKER_F_ANKLE * H);
  dims->toe_height = A_TOE * dims->ankle_height;
  dims->hip_half_width = given_or(s->hip_half_width, CT_WALKER_F_HIP_HALF * H);
}

void ct_walker_dimensions(const ct_walker_def* def, ct_walker_dims* dims) {
  double H = def->height, r = def->thigh_shank;
  double L = CT_WALKER_F_FOOT * H * def->foot_scale;
  const ct_walker_segments* s = &def->segments;

  // the upper body: explicit or the fractions (the latter's expressions as they always were)
  dims->torso = given_or(s->torso, CT_WALKER_F_TORSO * H);
  dims->lumbar = CT_WALKER_F_LUMBAR * H;
  dims->shoulder_z = s->torso > 0 ? s->torso - dims->lumbar
                                  : (CT_WALKER_F_TORSO - CT_WALKER_F_LUMBAR) * H;
  dims->shoulder_half_width = given_or(s->shoulder_half_width, CT_WALKER_F_SHOULDER_HALF * H);
  dims->upper_arm = given_or(s->upper_arm, CT_WALKER_F_UPPER_ARM * H);
  dims->forearm = given_or(s->forearm, CT_WALKER_F_FOREARM * H);
  dims->hand = CT_WALKER_F_HAND * H;
  if (ct_walker_segments_given(s)) {
    explicit_legs(def, dims);
    dims->standing_pelvis_z = dims->leg + dims->ankle_height;
    return;
  }

  // the legs: the sum thigh + shank scaled by leg_scale, split by the ratio
  dims->leg = CT_WALKER_F_LEG * H * def->leg_scale;
  dims->thigh = dims->leg * r / (1.0 + r);
  dims->shank = dims->leg / (1.0 + r);

  // the feet: lengths scaled by foot_scale, width and heights nominal
  dims->foot = L;
  dims->heel_back = L_HEEL * L;
  dims->foot_forward = L_FORWARD * L;
  dims->toes = L_TOES * L;
  dims->toe_base_forward = T_BASE * dims->toes;
  dims->foot_width = L_WIDTH * CT_WALKER_F_FOOT * H;
  dims->ankle_height = CT_WALKER_F_ANKLE * H;
  dims->toe_height = A_TOE * dims->ankle_height;

  dims->hip_half_width = CT_WALKER_F_HIP_HALF * H;
  dims->standing_pelvis_z = dims->leg + dims->ankle_height;
}

// ---------------------------------------------------------------- MJCF text
typedef struct {
  char* buf;
  int sz;
  int len;
  int overflow;
} ct_wr_;

static void wr(ct_wr_* w, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

// append formatted text; remember an overflow instead of writing past the end
static void wr(ct_wr_* w, const char* fmt, ...) {
  va_list ap;
  int n;
  if (w->overflow) return;
  va_start(ap, fmt);
  n = vsnprintf(w->buf + w->len, (size_t)(w->sz - w->len), fmt, ap);
  va_end(ap);
  if (n < 0 || n >= w->sz - w->len) {
    w->overflow = 1;
    return;
  }
  w->len += n;
}

// +0 for a zero of either sign, so that "-0" never appears in the text
static double nz(double v) { return v == 0.0 ? 0.0 : v; }

static double rad(double deg) { return deg * mjPI / 180.0; }

#define G "%.10g"

// a body's inertial (ct_anthro.h): mass, centre of mass, principal moments on its axes
static void wr_inertial(ct_wr_* w, const char* indent, const ct_anthro_body* b) {
  wr(w, "%s<inertial pos=\"" G " " G " " G "\" mass=\"" G "\" diaginertia=\"" G " " G " " G
        "\"/>\n",
     indent, nz(b->com[0]), nz(b->com[1]), nz(b->com[2]), b->mass, b->inertia[0], b->inertia[1],
     b->inertia[2]);
}

// a limited hinge
static void wr_hinge(ct_wr_* w, const char* indent, const char* side, const char* name,
                     const char* axis, double lo_deg, double hi_deg) {
  wr(w, "%s<joint name=\"%s%s\" axis=\"%s\" range=\"" G " " G "\"/>\n", indent, side, name, axis,
     nz(rad(lo_deg)), nz(rad(hi_deg)));
}

// a visual capsule along z from z0 to z1 at (x, y)
static void wr_capsule_z(ct_wr_* w, const char* indent, const char* name, double x, double y,
                         double z0, double z1, double r) {
  wr(w, "%s<geom name=\"%s\" type=\"capsule\" fromto=\"" G " " G " " G " " G " " G " " G
        "\" size=\"" G "\"/>\n",
     indent, name, nz(x), nz(y), nz(z0), nz(x), nz(y), nz(z1), r);
}

// the name of a leg joint without its side prefix (CT_LEG_JOINT_LIST)
#define LEG_JOINT(id) ct_walker_leg_joint_short[CT_LEG_##id]

// one leg from the hip down; side CT_RIGHT or CT_LEFT
static void wr_leg(ct_wr_* w, const ct_walker_dims* d, double H, int side,
                   const ct_anthro_body* ab) {
  const char* p = side == CT_RIGHT ? "r_" : "l_";
  double s = side == CT_RIGHT ? -1.0 : 1.0;   // y of this side's hip
  // mirrored axes, so that the signs hold on both sides: abduction moves the foot away from
  // the midline, external rotation turns the toes outward, inversion turns the sole inward
  const char* abd_axis = side == CT_RIGHT ? "-1 0 0" : "1 0 0";
  const char* rot_axis = side == CT_RIGHT ? "0 0 -1" : "0 0 1";
  const char* inv_axis = side == CT_RIGHT ? "1 0 0" : "-1 0 0";
  double ah = d->ankle_height, th = d->toe_height, hw = 0.5 * d->foot_width;
  char name[32];

  // thigh: flexion about -y (forward), then abduction, then rotation about the thigh's axis
  wr(w, "      <body name=\"%sthigh\" pos=\"0 " G " 0\">\n", p, s * d->hip_half_width);
  wr_inertial(w, "        ", &ab[0]);
  wr_hinge(w, "        ", p, LEG_JOINT(HIP_FLEX), "0 -1 0", HIP_FLEX_LO, HIP_FLEX_HI);
  wr_hinge(w, "        ", p, LEG_JOINT(HIP_ABD), abd_axis, HIP_ABD_LO, HIP_ABD_HI);
  wr_hinge(w, "        ", p, LEG_JOINT(HIP_ROT), rot_axis, HIP_ROT_LO, HIP_ROT_HI);
  snprintf(name, sizeof(name), "%sthigh", p);
  wr_capsule_z(w, "        ", name, 0, 0, 0, -d->thigh, R_THIGH * H);

  // shank: knee flexion about +y (the foot goes back)
  wr(w, "        <body name=\"%sshank\" pos=\"0 0 " G "\">\n", p, -d->thigh);
  wr_inertial(w, "          ", &ab[1]);
  wr_hinge(w, "          ", p, LEG_JOINT(KNEE), "0 1 0", KNEE_LO, KNEE_HI);
  snprintf(name, sizeof(name), "%sshank", p);
  wr_capsule_z(w, "          ", name, 0, 0, 0, -d->shank, R_SHANK * H);

  // foot: origin at the ankle joint; dorsiflexion about -y (toes up), then inversion about
  // the foot's long axis; the box spans heel to toe joint, sole to ankle height
  wr(w, "          <body name=\"%sfoot\" pos=\"0 0 " G "\">\n", p, -d->shank);
  wr_inertial(w, "            ", &ab[2]);
  wr_hinge(w, "            ", p, LEG_JOINT(ANKLE_FLEX), "0 -1 0", ANKLE_FLEX_LO, ANKLE_FLEX_HI);
  wr_hinge(w, "            ", p, LEG_JOINT(ANKLE_INV), inv_axis, ANKLE_INV_LO, ANKLE_INV_HI);
  wr(w, "            <geom name=\"%sfoot\" class=\"sole\" pos=\"" G " 0 " G "\" size=\"" G " " G
        " " G "\"/>\n",
     p, nz(0.5 * (d->foot_forward - d->heel_back)), -0.5 * ah,
     0.5 * (d->foot_forward + d->heel_back), hw, 0.5 * ah);
  wr(w, "            <site name=\"%sheel\" pos=\"" G " 0 " G "\"/>\n", p, -d->heel_back, -ah);
  wr(w, "            <site name=\"%sfoot_base\" pos=\"" G " 0 " G "\"/>\n", p, d->foot_forward,
     -ah);

  // toes: origin at the toe joint, toe_height above the sole; extension about -y (tip up);
  // the box is centred on the joint's axis, its underside on the sole
  wr(w, "            <body name=\"%stoes\" pos=\"" G " 0 " G "\">\n", p, d->foot_forward,
     -ah + th);
  wr_inertial(w, "              ", &ab[3]);
  wr_hinge(w, "              ", p, LEG_JOINT(TOE), "0 -1 0", TOE_LO, TOE_HI);
  wr(w, "              <geom name=\"%stoes\" class=\"sole\" pos=\"" G " 0 0\" size=\"" G " " G
        " " G "\"/>\n",
     p, 0.5 * d->toes, 0.5 * d->toes, hw, th);
  wr(w, "              <site name=\"%stoe_base\" pos=\"" G " 0 " G "\"/>\n", p,
     d->toe_base_forward, -th);
  wr(w, "              <site name=\"%stoe_tip\" pos=\"" G " 0 " G "\"/>\n", p, d->toes, -th);
  wr(w, "            </body>\n");
  wr(w, "          </body>\n");
  wr(w, "        </body>\n");
  wr(w, "      </body>\n");
}

// one arm from the shoulder down
static void wr_arm(ct_wr_* w, const ct_walker_dims* d, double H, int side,
                   const ct_anthro_body* ab) {
  const char* p = side == CT_RIGHT ? "r_" : "l_";
  double s = side == CT_RIGHT ? -1.0 : 1.0;
  double ua = d->upper_arm, fa = d->forearm, rh = R_HAND * H, shoulder_z = d->shoulder_z;
  char name[32];

  // shoulder and elbow flexion about -y: the arm / the hand forward
  wr(w, "        <body name=\"%supper_arm\" pos=\"0 " G " " G "\">\n", p,
     s * d->shoulder_half_width, shoulder_z);
  wr_inertial(w, "          ", &ab[0]);
  wr_hinge(w, "          ", p, "shoulder_flex", "0 -1 0", SHOULDER_LO, SHOULDER_HI);
  snprintf(name, sizeof(name), "%supper_arm", p);
  wr_capsule_z(w, "          ", name, 0, 0, 0, -ua, R_UPPER_ARM * H);
  wr(w, "          <body name=\"%sforearm\" pos=\"0 0 " G "\">\n", p, -ua);
  wr_inertial(w, "            ", &ab[1]);
  wr_hinge(w, "            ", p, "elbow", "0 -1 0", ELBOW_LO, ELBOW_HI);
  snprintf(name, sizeof(name), "%sforearm", p);
  wr_capsule_z(w, "            ", name, 0, 0, 0, -fa, R_FOREARM * H);
  snprintf(name, sizeof(name), "%shand", p);
  wr_capsule_z(w, "            ", name, 0, 0, -fa - rh, -fa - d->hand + rh, rh);
  wr(w, "          </body>\n");
  wr(w, "        </body>\n");
}

// one MJCF part of a terrain (nothing for the flat ground)
static void wr_terrain(ct_wr_* w, const ct_terrain* terrain, int part) {
  static const char* const soles[4] = {"r_foot", "r_toes", "l_foot", "l_toes"};
  char tmp[1024];
  int n = ct_terrain_mjcf(terrain, part, soles, 4, tmp, (int)sizeof(tmp));
  if (n < 0) w->overflow = 1;   // (never: 1 kB holds any part)
  if (n > 0) wr(w, "%s", tmp);
}

// the header comment: what generated the text, and with which definition
static void wr_header(ct_wr_* w, const ct_walker_def* def, const ct_walker_dims* d) {
  wr(w, "<!-- ct walker: generated by ct_walker_mjcf (solver/src/walk/ct_walker.c); do not edit.\n");
  wr(w, "     height " G " m, leg_scale " G ", thigh_shank " G ", foot_scale " G
         ", margin " G " m,\n     mass " G " kg.\n",
     def->height, def->leg_scale, def->thigh_shank, def->foot_scale, def->margin, def->mass);
  if (ct_walker_segments_given(&def->segments)) {
    wr(w, "     body %s, segments (m):", ct_walker_body_names[def->body]);
    for (int i = 0; i < CT_WALKER_NSEGMENTS; i++)
      wr(w, "%s %s " G, i % 4 == 3 ? "\n    " : "", ct_walker_segment_keys[i],
         ct_walker_segment_carray(&def->segments)[i]);
    wr(w, ".\n");
  }
  wr(w, "     standing pelvis (hip joints) height " G " m. docs/walker.md explains the model;\n",
     d->standing_pelvis_z);
  wr(w, "     mujoco_models/walker.xml is regenerated by CT_WRITE_MODELS=1 tests/test_walker. -->\n");
}

int ct_walker_mjcf(const ct_walker_def* def, char* buf, int buf_sz) {
  return ct_walker_mjcf_terrain(def, NULL, buf, buf_sz);
}
int ct_walker_mjcf_terrain(const ct_walker_def* def, const ct_terrain* terrain, char* buf,
                           int buf_sz) {
  ct_wr_ w;
  ct_walker_dims d;
  ct_anthro_body ab[CT_AB_COUNT];
  double H, shoulder_z, margin;

  if (!buf || buf_sz <= 0) return -1;
  buf[0] = '\0';
  if (ct_walker_check(def, NULL, 0) != CT_OK) return -1;
  w.buf = buf;
  w.sz = buf_sz;
  w.len = 0;
  w.overflow = 0;
  ct_walker_dimensions(def, &d);
  H = def->height;
  ct_anthro_walker(&d, H, def->mass, ab);
  margin = def->margin;
  shoulder_z = d.shoulder_z;   // shoulder joints in the torso frame

  wr_header(&w, def, &d);
  wr(&w, "<mujoco model=\"ct_walker\">\n");
  wr(&w, "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n");
  wr(&w, "  <option timestep=\"0.002\" gravity=\"0 0 -9.81\"/>\n");
  // mjData sized to the walker (MuJoCo 2.2: njmax, nconmax, nstack; `memory` is 2.3's), not
  // MuJoCo's defaults (njmax 500, nconmax 100, a stack guessed from njmax: 14.6 MB that
  // mj_makeData clears, about 9 ms each): docs/benchmark.md, "Sweep set-up cost"; a terrain
  // model keeps the defaults but the contacts' room its heightfield needs (docs/terrain.md)
  if (terrain && !ct_terrain_is_flat(terrain))
    wr_terrain(&w, terrain, CT_TERRAIN_MJCF_SIZE);
  else
    wr(&w, "  <size njmax=\"%d\" nconmax=\"%d\" nstack=\"%d\"/>\n", WALKER_NJMAX, WALKER_NCONMAX,
       WALKER_NSTACK);
  wr(&w, "  <visual>\n    <global offwidth=\"1280\" offheight=\"720\"/>\n  </visual>\n");
  wr(&w, "  <asset>\n");
  wr(&w, "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\".85 .85 .85\""
         " rgb2=\".7 .7 .7\" width=\"64\" height=\"64\"/>\n");
  wr(&w, "    <material name=\"grid\" texture=\"grid\" texrepeat=\"2 2\" texuniform=\"true\"/>\n");
  wr_terrain(&w, terrain, CT_TERRAIN_MJCF_ASSET);
  wr(&w, "  </asset>\n");

  // defaults: nothing collides but the soles (class sole: contype 2, conaffinity 1) and the
  // floor (contype 1, conaffinity 2); a pair collides if contype & conaffinity of the other
  // is nonzero, so soles meet only the floor; margin = gap reports near contacts, unused
  wr(&w, "  <default>\n");
  wr(&w, "    <joint limited=\"true\"/>\n");
  wr(&w, "    <geom contype=\"0\" conaffinity=\"0\" group=\"1\" density=\"" G
         "\" rgba=\".75 .6 .5 1\"/>\n",
     DENSITY);
  wr(&w, "    <site size=\"" G "\" group=\"2\" rgba=\"1 .1 .1 1\"/>\n", 0.005 * H);
  wr(&w, "    <default class=\"sole\">\n");
  wr(&w, "      <geom type=\"box\" contype=\"2\" conaffinity=\"1\" group=\"0\" margin=\"" G
         "\" gap=\"" G "\" rgba=\".35 .35 .45 1\"/>\n",
     margin, margin);
  wr(&w, "    </default>\n");
  wr(&w, "  </default>\n");

  wr(&w, "  <worldbody>\n");
  wr(&w, "    <light name=\"sun\" directional=\"true\" pos=\"0 0 4\" dir=\"0 0 -1\"/>\n");
  wr(&w, "    <geom name=\"floor\" type=\"plane\" size=\"20 20 0.05\" material=\"grid\""
         " contype=\"1\" conaffinity=\"2\" group=\"0\" rgba=\"1 1 1 1\"/>\n");
  wr_terrain(&w, terrain, CT_TERRAIN_MJCF_GEOM);

  // pelvis: origin midway between the hip joints, standing height
  wr(&w, "    <body name=\"pelvis\" pos=\"0 0 " G "\">\n", d.standing_pelvis_z);
  wr(&w, "      <freejoint name=\"root\"/>\n");
  wr_inertial(&w, "      ", &ab[CT_AB_PELVIS]);
  wr(&w, "      <camera name=\"side\" mode=\"trackcom\" pos=\"0 -4 0.2\""
         " xyaxes=\"1 0 0 0 0 1\"/>\n");
  wr(&w, "      <geom name=\"pelvis\" type=\"capsule\" fromto=\"0 " G " " G " 0 " G " " G
         "\" size=\"" G "\"/>\n",
     -d.hip_half_width, 0.5 * CT_WALKER_F_LUMBAR * H, d.hip_half_width,
     0.5 * CT_WALKER_F_LUMBAR * H, R_PELVIS * H);

  // upper body: lumbar tilt about +y (forward), then torsion about the trunk's axis (-z, so
  // that thorax_torsion > 0 is the encoding's rotz(-thorax))
  wr(&w, "      <body name=\"torso\" pos=\"0 0 " G "\">\n", CT_WALKER_F_LUMBAR * H);
  wr_inertial(&w, "        ", &ab[CT_AB_TORSO]);
  wr_hinge(&w, "        ", "", "lumbar_tilt", "0 1 0", LUMBAR_LO, LUMBAR_HI);
  wr_hinge(&w, "        ", "", "thorax_torsion", "0 0 -1", THORAX_LO, THORAX_HI);
  wr_capsule_z(&w, "        ", "torso", 0, 0, R_TORSO * H, shoulder_z - R_TORSO * H,
               R_TORSO * H);
  wr(&w, "        <geom name=\"shoulders\" type=\"capsule\" fromto=\"0 " G " " G " 0 " G " " G
         "\" size=\"" G "\"/>\n",
     -d.shoulder_half_width, shoulder_z, d.shoulder_half_width, shoulder_z,
     R_SHOULDERS * H);
  wr(&w, "        <body name=\"head\" pos=\"0 0 " G "\">\n", shoulder_z);
  wr_inertial(&w, "          ", &ab[CT_AB_HEAD]);
  wr_capsule_z(&w, "          ", "neck", 0, 0, 0, CT_WALKER_F_NECK * H, R_NECK * H);
  wr(&w, "          <geom name=\"head\" type=\"sphere\" pos=\"0 0 " G "\" size=\"" G "\"/>\n",
     (CT_WALKER_F_NECK + 0.5 * CT_WALKER_F_HEAD) * H, R_HEAD * H);
  wr(&w, "        </body>\n");
  wr_arm(&w, &d, H, CT_RIGHT, &ab[CT_AB_R_UPPER_ARM]);
  wr_arm(&w, &d, H, CT_LEFT, &ab[CT_AB_L_UPPER_ARM]);
  wr(&w, "      </body>\n");

  wr_leg(&w, &d, H, CT_RIGHT, &ab[CT_AB_R_THIGH]);
  wr_leg(&w, &d, H, CT_LEFT, &ab[CT_AB_L_THIGH]);
  wr(&w, "    </body>\n");
  wr(&w, "  </worldbody>\n");

  // foot and toes of one side touch at the toe joint: never a pair
  wr(&w, "  <contact>\n");
  wr(&w, "    <exclude body1=\"r_foot\" body2=\"r_toes\"/>\n");
  wr(&w, "    <exclude body1=\"l_foot\" body2=\"l_toes\"/>\n");
  wr_terrain(&w, terrain, CT_TERRAIN_MJCF_CONTACT);
  wr(&w, "  </contact>\n");
  wr(&w, "</mujoco>\n");

  if (w.overflow) {
    buf[0] = '\0';
    return -1;
  }
  return w.len;
}

ct_status ct_walker_write_mjcf(const ct_walker_def* def, const char* path, char* err,
                               int err_sz) {
  ct_status st;
  char* buf;
  FILE* fp;
  int n;
  size_t written;

  if ((st = ct_walker_check(def, err, err_sz)) != CT_OK) return st;
  if (!path) {
    if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "walker: no output path given");
    return CT_ERR_ARG;
  }
  buf = (char*)malloc(CT_WALKER_MJCF_MAX);
  if (!buf) return CT_ERR_NOMEM;
  n = ct_walker_mjcf(def, buf, CT_WALKER_MJCF_MAX);
  if (n < 0) {
    free(buf);
    if (err && err_sz > 0)
      snprintf(err, (size_t)err_sz, "walker: MJCF text longer than CT_WALKER_MJCF_MAX");
    return CT_ERR_SIZE;
  }
  fp = fopen(path, "wb");
  if (!fp) {
    free(buf);
    if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "%s: cannot open for writing", path);
    return CT_ERR_IO;
  }
  written = fwrite(buf, 1, (size_t)n, fp);
  free(buf);
  if (fclose(fp) != 0 || written != (size_t)n) {
    if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "%s: write failed", path);
    return CT_ERR_IO;
  }
  return CT_OK;
}

mjModel* ct_walker_load(const ct_walker_def* def, char* err, int err_sz) {
  return ct_walker_load_terrain(def, NULL, err, err_sz);
}

mjModel* ct_walker_load_terrain(const ct_walker_def* def, const ct_terrain* terrain, char* err,
                                int err_sz) {
  mjModel* m;
  char* buf;
  if (ct_walker_check(def, err, err_sz) != CT_OK) return NULL;
  if (!(buf = (char*)malloc(CT_WALKER_MJCF_MAX))) {
    if (err && err_sz > 0) snprintf(err, (size_t)err_sz, "walker: out of memory");
    return NULL;
  }
  if (ct_walker_mjcf_terrain(def, terrain, buf, CT_WALKER_MJCF_MAX) < 0) {
    free(buf);
    if (err && err_sz > 0)
      snprintf(err, (size_t)err_sz, "walker: MJCF text longer than CT_WALKER_MJCF_MAX");
    return NULL;
  }
  m = ct_model_from_string(buf, err, err_sz);
  free(buf);
  if (m && ct_terrain_apply(terrain, m, err, err_sz) != CT_OK) mj_deleteModel(m), m = NULL;
  return m;
}
