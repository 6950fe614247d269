// test_boulic.c: the Boulic walking coach (ct_boulic.h): range checks, the global parameters
// against the properties of shared/docs/walking-model.md, continuity across the gait classes
// and in time, left/right symmetry, signs, and the personification gains. Prints the table of
// measured properties quoted in docs/coach-boulic.md.
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "ct/motion/ct_boulic.h"
#include "ct_test.h"

#define TWO_PI 6.283185307179586
#define DEG (3.14159265358979323846 / 180.0)
#define HT_OF(h) (0.491 * (h))

// ---------------------------------------------------------------- helpers
#define NVEC 27
static const char* vec_name[NVEC] = {
    "pelvis_x", "pelvis_y", "pelvis_z", "pelvis_tilt", "pelvis_list", "pelvis_torsion",
    "trunk_tilt", "thorax_torsion", "hip_flex_r", "hip_flex_l", "hip_abd_r", "hip_abd_l",
    "hip_rot_r", "hip_rot_l", "knee_r", "knee_l", "ankle_r", "ankle_l", "ankle_inv_r",
    "ankle_inv_l", "toe_r", "toe_l", "shoulder_r", "shoulder_l", "elbow_r", "elbow_l", "phase"};

// every field of a pose as one vector (the order of vec_name)
static void pose_vec(const ct_gait_pose* p, double v[NVEC]) {
  int k = 0;
  for (int i = 0; i < 3; i++) v[k++] = p->pelvis_pos[i];
  v[k++] = p->pelvis_tilt;
  v[k++] = p->pelvis_list;
  v[k++] = p->pelvis_torsion;
  v[k++] = p->trunk_tilt;
  v[k++] = p->thorax_torsion;
  for (int s = 0; s < 2; s++) v[k++] = p->hip_flex[s];
  for (int s = 0; s < 2; s++) v[k++] = p->hip_abd[s];
  for (int s = 0; s < 2; s++) v[k++] = p->hip_rot[s];
  for (int s = 0; s < 2; s++) v[k++] = p->knee_flex[s];
  for (int s = 0; s < 2; s++) v[k++] = p->ankle_flex[s];
  for (int s = 0; s < 2; s++) v[k++] = p->ankle_inv[s];
  for (int s = 0; s < 2; s++) v[k++] = p->toe_flex[s];
  for (int s = 0; s < 2; s++) v[k++] = p->shoulder_flex[s];
  for (int s = 0; s < 2; s++) v[k++] = p->elbow_flex[s];
  v[k++] = p->phase;
}

static ct_boulic_def def_rv(double rv) {
  ct_boulic_def d = ct_default_boulic_def();
  d.speed = rv * HT_OF(d.height);
  return d;
}

static int make(ct_boulic* b, const ct_boulic_def* d) {
  char err[256] = "";
  ct_status st = ct_boulic_init(b, d, err, (int)sizeof(err));
  if (st != CT_OK) fprintf(stderr, "ct_boulic_init: %s\n", err);
  return st == CT_OK;
}

// largest difference between two coaches over nph phases (phase excluded from the wrap: both
// evaluated at the same cycles value); the field that gives it in *which
static double max_pose_diff(const ct_boulic* a, const ct_boulic* b, int nph, int* which) {
  double worst = 0.0;
  *which = -1;
  for (int k = 0; k < nph; k++) {
    ct_gait_pose pa, pb;
    double va[NVEC], vb[NVEC], c = (k + 0.37) / nph;
    ct_boulic_pose_cycles(a, c, &pa);
    ct_boulic_pose_cycles(b, c, &pb);
    pose_vec(&pa, va);
    pose_vec(&pb, vb);
    for (int i = 0; i < NVEC; i++) {
      if (fabs(va[i] - vb[i]) > worst) {
        worst = fabs(va[i] - vb[i]);
        *which = i;
      }
    }
  }
  return worst;
}

// ---------------------------------------------------------------- definition checks
static void test_check(void) {
  ct_boulic_def d = ct_default_boulic_def();
  ct_boulic b;
  char err[512] = "";
  const double ht = HT_OF(1.75);

  CT_CHECK(d.speed == 1.4 && d.height == 1.75 && d.hip_gain == 1.0 && d.knee_gain == 1.0 &&
           d.ankle_gain == 1.0 && d.step_gain == 1.0);
  CT_CHECK(ct_boulic_check(&d, err, (int)sizeof(err)) == CT_OK);

  // speeds outside RV in (0, 3] are refused with a message naming the speed
  double bad[5] = {0.0, -1.0, 3.0001 * ht, 10.0, NAN};
  for (int i = 0; i < 5; i++) {
    d = ct_default_boulic_def();
    d.speed = bad[i];
    err[0] = 0;
    CT_CHECK(ct_boulic_check(&d, err, (int)sizeof(err)) == CT_ERR_RANGE);
    CT_CHECK(strstr(err, "speed") != NULL);
    CT_CHECK(ct_boulic_init(&b, &d, err, (int)sizeof(err)) == CT_ERR_RANGE);
  }
  d = ct_default_boulic_def();
  d.speed = 2.9999 * ht;   // inside, beyond the usual validity 2.3
  CT_CHECK(make(&b, &d));
  {
    ct_boulic_summary s;
    ct_boulic_summarize(&b, &s);
    CT_CHECK(s.beyond_validity == 1 && s.gclass == CT_BOULIC_CLASS_C);
  }

  // other fields, each named
  struct { const char* name; size_t off; double v; } cases[] = {
      {"height", offsetof(ct_boulic_def, height), 0.9},
      {"height", offsetof(ct_boulic_def, height), 2.6},
      {"hip_gain", offsetof(ct_boulic_def, hip_gain), -0.1},
      {"knee_gain", offsetof(ct_boulic_def, knee_gain), 2.5},
      {"ankle_gain", offsetof(ct_boulic_def, ankle_gain), NAN},
      {"step_gain", offsetof(ct_boulic_def, step_gain), 0.4},
      {"hip_blend", offsetof(ct_boulic_def, hip_blend), 1.5}};
  for (size_t i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
    d = ct_default_boulic_def();
    *(double*)((char*)&d + cases[i].off) = cases[i].v;
    err[0] = 0;
    CT_CHECK(ct_boulic_check(&d, err, (int)sizeof(err)) == CT_ERR_RANGE);
    CT_CHECK(strstr(err, cases[i].name) != NULL);
  }

  // a step too short for the speed leaves no double support: refused, naming step_gain
  d = ct_default_boulic_def();
  d.speed = 2.5 * ht;
  d.step_gain = 0.6;
  err[0] = 0;
  CT_CHECK(ct_boulic_check(&d, err, (int)sizeof(err)) == CT_ERR_RANGE);
  CT_CHECK(strstr(err, "step_gain") != NULL && strstr(err, "double support") != NULL);

  CT_CHECK(ct_boulic_check(NULL, err, (int)sizeof(err)) == CT_ERR_ARG);
  d = ct_default_boulic_def();
  CT_CHECK(make(&b, &d));
  {
    ct_gait_pose p;
    CT_CHECK(ct_boulic_pose(&b, -0.1, &p) == CT_ERR_ARG);
    CT_CHECK(ct_boulic_pose(&b, INFINITY, &p) == CT_ERR_ARG);
    CT_CHECK(ct_boulic_pose(&b, 0.0, &p) == CT_OK);
  }
}

// ---------------------------------------------------------------- global parameters
typedef struct measured_ {
  double v, rv, dc, step, cadence, rds, dsupport;
  char cls;
  double hip_min, hip_max, knee_min, knee_max, ankle_min, ankle_max, stance_knee_max, early_ankle;
  double z_range, y_range, x_osc_range, list_range, torsion_range;
} measured;

// sample one cycle of a coach: ranges of the main curves (deg, m)
static measured measure(const ct_boulic* b) {
  measured m;
  ct_boulic_summary s;
  const int n = 2000;
  ct_boulic_summarize(b, &s);
  memset(&m, 0, sizeof(m));
  m.v = s.speed;
  m.rv = s.rv;
  m.dc = s.cycle_duration;
  m.step = s.step_length;
  m.cadence = s.cadence;
  m.rds = s.rel_support;
  m.dsupport = s.double_support;
  m.cls = s.gclass_name;
  m.hip_min = m.knee_min = m.ankle_min = 1e9;
  m.hip_max = m.knee_max = m.ankle_max = m.stance_knee_max = -1e9;
  m.early_ankle = 1e9;
  {
    double zmin = 1e9, zmax = -1e9, ymin = 1e9, ymax = -1e9, xmin = 1e9, xmax = -1e9;
    double lmin = 1e9, lmax = -1e9, tmin = 1e9, tmax = -1e9;
    for (int k = 0; k < n; k++) {
      ct_gait_pose p;
      double c = k / (double)n;
      ct_boulic_pose_cycles(b, c, &p);
      m.hip_min = fmin(m.hip_min, p.hip_flex[0] / DEG);
      m.hip_max = fmax(m.hip_max, p.hip_flex[0] / DEG);
      m.knee_min = fmin(m.knee_min, p.knee_flex[0] / DEG);
      m.knee_max = fmax(m.knee_max, p.knee_flex[0] / DEG);
      m.ankle_min = fmin(m.ankle_min, p.ankle_flex[0] / DEG);
      m.ankle_max = fmax(m.ankle_max, p.ankle_flex[0] / DEG);
      // loading response and mid stance, where real knees flex 15-20 deg (peak near 15 %)
      if (c >= 0.1 && c <= 0.4) {
        m.stance_knee_max = fmax(m.stance_knee_max, p.knee_flex[0] / DEG);
      }
      // early stance (loading response)
      if (c <= 0.2) m.early_ankle = fmin(m.early_ankle, p.ankle_flex[0] / DEG);
      zmin = fmin(zmin, p.pelvis_pos[2]);
      zmax = fmax(zmax, p.pelvis_pos[2]);
      ymin = fmin(ymin, p.pelvis_pos[1]);
      ymax = fmax(ymax, p.pelvis_pos[1]);
      xmin = fmin(xmin, p.pelvis_pos[0] - c * s.cycle_length);
      xmax = fmax(xmax, p.pelvis_pos[0] - c * s.cycle_length);
      lmin = fmin(lmin, p.pelvis_list / DEG);
      lmax = fmax(lmax, p.pelvis_list / DEG);
      tmin = fmin(tmin, p.pelvis_torsion / DEG);
      tmax = fmax(tmax, p.pelvis_torsion / DEG);
    }
    m.z_range = zmax - zmin;
    m.y_range = ymax - ymin;
    m.x_osc_range = xmax - xmin;
    m.list_range = lmax - lmin;
    m.torsion_range = tmax - tmin;
  }
  return m;
}

static void test_global_parameters(void) {
  // properties of shared/docs/walking-model.md at H = 1.75 m (tolerance 3 %)
  const double v[3] = {0.5, 1.4, 2.0}, step[3] = {0.44, 0.74, 0.88}, cad[3] = {68, 114, 136};
  measured m[3];
  for (int i = 0; i < 3; i++) {
    ct_boulic_def d = ct_default_boulic_def();
    ct_boulic b;
    ct_boulic_summary s;
    double hs[2], to[2];
    d.speed = v[i];
    CT_CHECK(make(&b, &d));
    ct_boulic_summarize(&b, &s);
    CT_CHECK_NEAR(s.step_length, step[i], 0.03 * step[i]);
    CT_CHECK_NEAR(s.cadence, cad[i], 0.03 * cad[i]);
    CT_CHECK_NEAR(s.step_length, 0.5 * s.cycle_length, 1e-15);
    CT_CHECK_NEAR(s.cadence, 120.0 / s.cycle_duration, 1e-12);
    CT_CHECK_NEAR(s.cycle_length / s.cycle_duration, v[i], 1e-12);   // V = Lc / Dc
    CT_CHECK(s.rel_support > 0.5 && s.rel_support < 0.752);
    CT_CHECK_NEAR(s.double_support, (s.rel_support - 0.5) * s.cycle_duration, 1e-12);
    ct_boulic_events(&b, hs, to);
    CT_CHECK(hs[CT_RIGHT] == 0.0 && hs[CT_LEFT] == 0.5);
    CT_CHECK_NEAR(to[CT_RIGHT], s.rel_support, 0.0);
    CT_CHECK_NEAR(to[CT_LEFT], s.rel_support - 0.5, 1e-15);
    m[i] = measure(&b);
  }
  // the documented weak points: a nearly straight knee in single support below RV 1.3 (3 deg)
  // and at 1.4 m/s (under 10 deg), a deep early-stance plantarflexion (about -18 deg)
  CT_CHECK(m[0].stance_knee_max < 3.5 && m[1].stance_knee_max < 10.0);
  CT_CHECK(m[0].early_ankle < -17.0 && m[1].early_ankle < -15.0);
  // stance about 62 % at 1.4 m/s
  CT_CHECK_NEAR(m[1].rds, 0.62, 0.01);
  CT_CHECK(m[0].cls == 'b' && m[1].cls == 'c' && m[2].cls == 'c');

  // the measured table of docs/coach-boulic.md
  printf("measured properties, H = 1.75 m (Ht = %.5f m)\n", HT_OF(1.75));
  printf("| V m/s | RV | class | Dc s | step m | cadence /min | stance RDs | double support s |"
         " hip deg | knee deg | knee max 10-40 pct deg | ankle deg | early-stance ankle min deg |"
         " z range cm | y range cm |"
         " x osc cm | list range deg | torsion range deg |\n");
  for (int i = 0; i < 3; i++) {
    printf("| %.1f | %.4f | %c | %.4f | %.4f | %.1f | %.4f | %.4f | %.1f .. %.1f | %.1f .. %.1f"
           " | %.1f | %.1f .. %.1f | %.1f | %.2f | %.2f | %.2f | %.1f | %.1f |\n",
           m[i].v, m[i].rv, m[i].cls, m[i].dc, m[i].step, m[i].cadence, m[i].rds, m[i].dsupport,
           m[i].hip_min, m[i].hip_max, m[i].knee_min, m[i].knee_max, m[i].stance_knee_max,
           m[i].ankle_min, m[i].ankle_max, m[i].early_ankle, 100 * m[i].z_range, 100 * m[i].y_range,
           100 * m[i].x_osc_range, m[i].list_range, m[i].torsion_range);
  }
}

// ---------------------------------------------------------------- continuity across classes
static void test_class_continuity(void) {
  const double joins[2] = {0.5, 1.3};
  const double eps = 1e-7;
  for (int j = 0; j < 2; j++) {
    ct_boulic lo, hi, lo2, hi2;
    ct_boulic_def dl = def_rv(joins[j] - eps), dh = def_rv(joins[j] + eps);
    ct_boulic_def dl2 = def_rv(joins[j] - 10 * eps), dh2 = def_rv(joins[j] + 10 * eps);
    int which = -1, which2 = -1;
    double diff, diff2;
    CT_CHECK(make(&lo, &dl) && make(&hi, &dh) && make(&lo2, &dl2) && make(&hi2, &dh2));
    CT_CHECK(lo.gclass + 1 == hi.gclass);   // the two sides are in different classes
    diff = max_pose_diff(&lo, &hi, 500, &which);
    diff2 = max_pose_diff(&lo2, &hi2, 500, &which2);
    // O(eps): bounded by a modest rate (rad or m per unit of RV) and scaling with eps
    if (!(diff < 20.0 * 2 * eps)) {
      fprintf(stderr, "class join RV = %.1f: |difference| %.3g in %s\n", joins[j], diff,
              which >= 0 ? vec_name[which] : "?");
    }
    CT_CHECK(diff < 20.0 * 2 * eps);
    CT_CHECK(diff2 > 3.0 * diff);
    printf("class join RV = %.1f: max |pose(RV+eps) - pose(RV-eps)| = %.3g (eps = %g, in %s), "
           "%.3g at 10 eps\n", joins[j], diff, eps, which >= 0 ? vec_name[which] : "-", diff2);
  }

  // without the hip blend the encoding's hip jumps at RV = 1.3 (knots -0.1 + 0.2u and 0.9
  // split apart): the same test fails, which is what the blend is for
  {
    ct_boulic lo, hi;
    ct_boulic_def dl = def_rv(1.3 - eps), dh = def_rv(1.3 + eps);
    int which = -1;
    double diff;
    dl.hip_blend = dh.hip_blend = 0.0;
    CT_CHECK(make(&lo, &dl) && make(&hi, &dh));
    diff = max_pose_diff(&lo, &hi, 500, &which);
    CT_CHECK(diff > 0.005);
    CT_CHECK(which == 8 || which == 9);   // a hip
    printf("without the hip blend: jump of %.3f deg in %s at RV = 1.3\n", diff / DEG,
           which >= 0 ? vec_name[which] : "-");
  }

  // beyond the blend (u >= hip_blend) the hip is the class c curve exactly
  {
    ct_boulic a, b;
    ct_boulic_def da = def_rv(1.3 + 1.7 * 0.15), db = da;
    int which = -1;
    db.hip_blend = 0.0;
    CT_CHECK(make(&a, &da) && make(&b, &db));
    CT_CHECK(max_pose_diff(&a, &b, 200, &which) == 0.0);
  }
}

// ---------------------------------------------------------------- continuity in time
static void test_time_continuity(void) {
  const double rvs[4] = {0.3, 1.0, 1.63, 2.8};
  for (int r = 0; r < 4; r++) {
    ct_boulic b;
    ct_boulic_def d = def_rv(rvs[r]);
    const int n = 20000;
    double dt, rate[NVEC] = {0};
    ct_gait_pose p0, p1;
    double v0[NVEC], v1[NVEC];
    CT_CHECK(make(&b, &d));
    dt = 3.0 * b.dc / n;
    // largest rate of change over three cycles: no jump anywhere (a jump of 0.001 rad would
    // show as 0.001 / dt, hundreds of rad/s)
    ct_boulic_pose(&b, 0.0, &p0);
    pose_vec(&p0, v0);
    for (int k = 1; k <= n; k++) {
      ct_boulic_pose(&b, k * dt, &p1);
      pose_vec(&p1, v1);
      for (int i = 0; i < NVEC - 1; i++) rate[i] = fmax(rate[i], fabs(v1[i] - v0[i]) / dt);
      memcpy(v0, v1, sizeof(v0));
    }
    for (int i = 0; i < NVEC - 1; i++) {
      double lim = i < 3 ? 5.0 : 40.0;   // m/s for translations, rad/s for angles
      if (!(rate[i] < lim)) fprintf(stderr, "RV %.2f: %s changes at %.3g /s\n", rvs[r],
                                    vec_name[i], rate[i]);
      CT_CHECK(rate[i] < lim);
    }
    // across the wrap t = k Dc: every angle and the lateral and vertical translations equal
    for (int k = 1; k <= 3; k++) {
      double tk = k * b.dc, h = 1e-9;
      ct_boulic_pose(&b, tk - h, &p0);
      ct_boulic_pose(&b, tk + h, &p1);
      pose_vec(&p0, v0);
      pose_vec(&p1, v1);
      for (int i = 0; i < NVEC - 1; i++) CT_CHECK_NEAR(v0[i], v1[i], 1e-6);
      CT_CHECK(p0.phase > 0.999 && p1.phase < 0.001);
    }
    // the piecewise list joins at 0.15, 0.5, 0.65 (and 0) with its slope
    {
      const double at[4] = {0.15, 0.5, 0.65, 1.0};
      for (int i = 0; i < 4; i++) {
        const double h = 1e-7;
        ct_gait_pose a, c, a2, c2;
        ct_boulic_pose_cycles(&b, at[i] - h, &a);
        ct_boulic_pose_cycles(&b, at[i] + h, &c);
        ct_boulic_pose_cycles(&b, at[i] - 2 * h, &a2);
        ct_boulic_pose_cycles(&b, at[i] + 2 * h, &c2);
        CT_CHECK_NEAR(a.pelvis_list, c.pelvis_list, 1e-9);
        CT_CHECK_NEAR((a.pelvis_list - a2.pelvis_list) / h, (c2.pelvis_list - c.pelvis_list) / h,
                      1e-4);
      }
    }
  }
}

// ---------------------------------------------------------------- symmetry and signs
static void test_left_right(void) {
  const double rvs[3] = {0.3, 1.0, 2.0};
  for (int r = 0; r < 3; r++) {
    ct_boulic b;
    ct_boulic_def d = def_rv(rvs[r]);
    double worst = 0.0;
    CT_CHECK(make(&b, &d));
    for (int k = 0; k < 400; k++) {
      ct_gait_pose p, q;
      double c = k / 400.0 + 0.0013;
      ct_boulic_pose_cycles(&b, c, &p);
      ct_boulic_pose_cycles(&b, c + 0.5, &q);
      // left leg now = right leg half a cycle later
      worst = fmax(worst, fabs(p.hip_flex[CT_LEFT] - q.hip_flex[CT_RIGHT]));
      worst = fmax(worst, fabs(p.knee_flex[CT_LEFT] - q.knee_flex[CT_RIGHT]));
      worst = fmax(worst, fabs(p.ankle_flex[CT_LEFT] - q.ankle_flex[CT_RIGHT]));
      worst = fmax(worst, fabs(p.shoulder_flex[CT_LEFT] - q.shoulder_flex[CT_RIGHT]));
      worst = fmax(worst, fabs(p.elbow_flex[CT_LEFT] - q.elbow_flex[CT_RIGHT]));
      worst = fmax(worst, fabs(p.hip_rot[CT_LEFT] - q.hip_rot[CT_RIGHT]));
      // and the other way round
      worst = fmax(worst, fabs(q.hip_flex[CT_LEFT] - p.hip_flex[CT_RIGHT]));
      worst = fmax(worst, fabs(q.knee_flex[CT_LEFT] - p.knee_flex[CT_RIGHT]));
      // the half-cycle symmetric body motions: list and torsion change sign, z repeats
      CT_CHECK_NEAR(q.pelvis_torsion, -p.pelvis_torsion, 1e-12);
      CT_CHECK_NEAR(q.pelvis_pos[2], p.pelvis_pos[2], 1e-12);
      CT_CHECK_NEAR(q.pelvis_pos[1], -p.pelvis_pos[1], 1e-12);
    }
    CT_CHECK(worst < 1e-12);
  }
}

static void test_signs(void) {
  ct_boulic b;
  ct_boulic_def d = ct_default_boulic_def();   // 1.4 m/s, class c
  ct_gait_pose p;
  double trunk_min = 1e9, trunk_max = -1e9;
  CT_CHECK(make(&b, &d));

  // right heel strike: right thigh forward, left thigh back, right arm back, left arm forward,
  // right side of the pelvis forward (encoding torsion < 0)
  ct_boulic_pose_cycles(&b, 0.0, &p);
  CT_CHECK(p.hip_flex[CT_RIGHT] > 20 * DEG);
  CT_CHECK(p.hip_flex[CT_LEFT] < -5 * DEG);
  CT_CHECK(p.shoulder_flex[CT_RIGHT] < -10 * DEG && p.shoulder_flex[CT_LEFT] > 10 * DEG);
  CT_CHECK(p.pelvis_torsion < 0.0);
  CT_CHECK(p.knee_flex[CT_RIGHT] < 10 * DEG);
  CT_CHECK(p.hip_rot[CT_RIGHT] > 0.0 && p.hip_rot[CT_LEFT] == p.hip_rot[CT_RIGHT]);
  CT_CHECK_NEAR(p.hip_rot[CT_RIGHT], (8.5 - 1.4 * b.rv) * DEG, 1e-12);

  // mid right stance: body over the right foot (y < 0), pelvis dropping on the left (list < 0
  // is a negative rotation about +x, left hip down), right ankle dorsiflexed, knee near straight
  ct_boulic_pose_cycles(&b, 0.35, &p);
  CT_CHECK(p.pelvis_pos[1] < -0.02);
  CT_CHECK(p.pelvis_list < -1 * DEG);
  CT_CHECK(p.ankle_flex[CT_RIGHT] > 0.0);
  CT_CHECK(p.knee_flex[CT_RIGHT] < 6 * DEG);
  // right toe-off: plantarflexed; right swing: knee flexed far
  ct_boulic_pose_cycles(&b, b.rds, &p);
  CT_CHECK(p.ankle_flex[CT_RIGHT] < -20 * DEG);
  ct_boulic_pose_cycles(&b, 0.72, &p);
  CT_CHECK(p.knee_flex[CT_RIGHT] > 60 * DEG);

  // the upper body only leans forward (0 .. 2 A1), the pelvis segment never tilts; the fields
  // the model lacks are zero
  for (int k = 0; k < 200; k++) {
    ct_boulic_pose_cycles(&b, k / 200.0, &p);
    trunk_min = fmin(trunk_min, p.trunk_tilt);
    trunk_max = fmax(trunk_max, p.trunk_tilt);
    CT_CHECK(p.pelvis_tilt == 0.0);
    CT_CHECK(p.hip_abd[0] == 0.0 && p.hip_abd[1] == 0.0 && p.toe_flex[0] == 0.0 &&
             p.toe_flex[1] == 0.0 && p.ankle_inv[0] == 0.0 && p.ankle_inv[1] == 0.0);
    CT_CHECK(p.pelvis_pos[2] <= 1e-15);
  }
  CT_CHECK(trunk_min >= -1e-15);
  CT_CHECK_NEAR(trunk_max, 4.0 * DEG, 0.01 * DEG);

  // class a below RV 0.5 (erratum): the body still moves over the stance foot
  d = def_rv(0.4);
  CT_CHECK(make(&b, &d));
  ct_boulic_pose_cycles(&b, 0.35, &p);
  CT_CHECK(p.pelvis_pos[1] < 0.0);
}

// ---------------------------------------------------------------- personification
// cycle mean of one field by the midpoint rule
static double field_mean(const ct_boulic* b, int field) {
  const int n = 4000;
  double sum = 0.0, v[NVEC];
  for (int k = 0; k < n; k++) {
    ct_gait_pose p;
    ct_boulic_pose_cycles(b, (k + 0.5) / n, &p);
    pose_vec(&p, v);
    sum += v[field];
  }
  return sum / n;
}

static void test_gains(void) {
  const double rvs[3] = {0.4, 1.0, 1.35};   // class a, b, c inside the hip blend
  for (int r = 0; r < 3; r++) {
    ct_boulic b1, bg, b0;
    ct_boulic_def d1 = def_rv(rvs[r]), dg = d1, d0 = d1;
    double worst = 0.0;
    dg.hip_gain = 1.5;
    dg.knee_gain = 1.3;
    dg.ankle_gain = 0.5;
    d0.hip_gain = d0.knee_gain = d0.ankle_gain = 0.0;
    CT_CHECK(make(&b1, &d1) && make(&bg, &dg) && make(&b0, &d0));
    // the centres: exact cycle means (hip, ankle) and the cycle minimum (knee)
    CT_CHECK_NEAR(b1.hip_ref, field_mean(&b1, 8), 1e-6);
    CT_CHECK_NEAR(b1.ankle_ref, field_mean(&b1, 16), 1e-6);
    CT_CHECK_NEAR(bg.hip_ref, b1.hip_ref, 0.0);
    for (int k = 0; k < 300; k++) {
      ct_gait_pose p1, pg, p0;
      double c = k / 300.0;
      ct_boulic_pose_cycles(&b1, c, &p1);
      ct_boulic_pose_cycles(&bg, c, &pg);
      ct_boulic_pose_cycles(&b0, c, &p0);
      for (int s = 0; s < 2; s++) {
        double hip = b1.hip_ref + 1.5 * (p1.hip_flex[s] - b1.hip_ref);
        double knee = b1.knee_ref + 1.3 * (p1.knee_flex[s] - b1.knee_ref);
        double ankle = b1.ankle_ref + 0.5 * (p1.ankle_flex[s] - b1.ankle_ref);
        worst = fmax(worst, fabs(pg.hip_flex[s] - hip));
        worst = fmax(worst, fabs(pg.knee_flex[s] - knee));
        worst = fmax(worst, fabs(pg.ankle_flex[s] - ankle));
        // the knee never goes below its cycle minimum; gain 0 freezes each joint at its centre
        CT_CHECK(pg.knee_flex[s] >= b1.knee_ref - 1e-12);
        CT_CHECK_NEAR(p0.hip_flex[s], b1.hip_ref, 1e-15);
        CT_CHECK_NEAR(p0.knee_flex[s], b1.knee_ref, 1e-15);
      }
      // the gains touch nothing else
      CT_CHECK(pg.shoulder_flex[0] == p1.shoulder_flex[0] && pg.pelvis_list == p1.pelvis_list);
    }
    CT_CHECK(worst < 1e-12);
    // gains keep the hip and ankle cycle means
    CT_CHECK_NEAR(field_mean(&bg, 8), field_mean(&b1, 8), 1e-6);
    CT_CHECK_NEAR(field_mean(&bg, 16), field_mean(&b1, 16), 1e-6);
  }

  // step_gain: longer steps at the same speed, a longer cycle, the same progression speed
  {
    ct_boulic b1, bs;
    ct_boulic_def d1 = ct_default_boulic_def(), ds = d1;
    ct_boulic_summary s1, ss;
    ct_gait_pose p;
    ds.step_gain = 1.25;
    CT_CHECK(make(&b1, &d1) && make(&bs, &ds));
    ct_boulic_summarize(&b1, &s1);
    ct_boulic_summarize(&bs, &ss);
    CT_CHECK_NEAR(ss.step_length, 1.25 * s1.step_length, 1e-12);
    CT_CHECK_NEAR(ss.cycle_duration, 1.25 * s1.cycle_duration, 1e-12);
    CT_CHECK_NEAR(ss.cadence, s1.cadence / 1.25, 1e-9);
    CT_CHECK_NEAR(ss.rel_support, 0.752 - 0.143 / ss.cycle_duration, 1e-12);
    CT_CHECK(ss.rv == s1.rv && ss.gclass == s1.gclass);
    // mean progression V t: after whole cycles the pelvis is Lc per cycle ahead, at V
    ct_gait_pose q;
    ct_boulic_pose(&bs, 0.0, &q);
    ct_boulic_pose(&bs, 4.0 * ss.cycle_duration, &p);
    CT_CHECK_NEAR(p.pelvis_pos[0] - q.pelvis_pos[0], 4.0 * ss.cycle_length, 1e-9);
    CT_CHECK_NEAR(p.pelvis_pos[0] - q.pelvis_pos[0], 4.0 * ss.cycle_duration * d1.speed, 1e-9);
  }
}

int main(void) {
  test_check();
  test_global_parameters();
  test_class_continuity();
  test_time_continuity();
  test_left_right();
  test_signs();
  test_gains();
  return ct_test_finish("test_boulic");
}
