// test_gaitdata.c: the normative gait-data coach (ct_gaitdata.h) on the real CSV of
// shared/data/gait, and the loader on corrupted copies of it.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/motion/ct_gaitdata.h"
#include "ct_test.h"

#define CSV_PATH CT_SOURCE_DIR "/../shared/data/gait/schwartz2008_kinematics_means.csv"
#define DEG (3.14159265358979323846 / 180.0)
#define MAX_LINES 400
#define LINE_SZ 512

static ct_gaitdata_table table;   // 24 kB: static rather than on the stack
static char lines[MAX_LINES][LINE_SZ];
static int nlines = 0;

// the real file's lines, to build corrupted copies from
static int read_lines(void) {
  FILE* f = fopen(CSV_PATH, "r");
  if (!f) return 0;
  while (nlines < MAX_LINES && fgets(lines[nlines], LINE_SZ, f)) nlines++;
  fclose(f);
  return nlines;
}

// write the real lines into path, skipping line `skip` (1-based, 0 = none), replacing line
// `repl` by `text` (1-based, 0 = none), and dropping field `drop_field` (0-based, -1 = none)
static void write_variant(const char* path, int skip, int repl, const char* text,
                          int drop_field) {
  FILE* f = fopen(path, "w");
  if (!f) return;
  for (int i = 0; i < nlines; i++) {
    const char* l = lines[i];
    if (i + 1 == skip) continue;
    if (i + 1 == repl) l = text;
    if (drop_field >= 0 && l[0] != '#') {
      // copy every field but one
      int field = 0;
      int first = 1;
      const char* p = l;
      while (*p && *p != '\n') {
        const char* q = p;
        while (*q && *q != ',' && *q != '\n') q++;
        if (field != drop_field) {
          if (!first) fputc(',', f);
          fwrite(p, 1, (size_t)(q - p), f);
          first = 0;
        }
        field++;
        p = (*q == ',') ? q + 1 : q;
      }
      fputc('\n', f);
    } else {
      fputs(l, f);
    }
  }
  fclose(f);
}

// out = line with its field j (0-based) replaced by text
static void replace_field(char* out, int out_sz, const char* line, int j, const char* text) {
  int field = 0, n = 0;
  for (const char* p = line; *p && n < out_sz - 1; p++) {
    if (*p == ',') {
      field++;
      out[n++] = ',';
      if (field == j)
        for (const char* t = text; *t && n < out_sz - 1; t++) out[n++] = *t;
      continue;
    }
    if (field != j) out[n++] = *p;
  }
  out[n] = '\0';
}

static ct_gaitdata_def def_at_vstar(double vstar) {
  ct_gaitdata_def def = ct_default_gaitdata_def();
  def.speed = vstar * sqrt(def.g * def.leg_length);
  return def;
}

// ---------------------------------------------------------------- the real file
static void test_load(void) {
  char err[512] = "";
  ct_status st = ct_gaitdata_load(&table, CSV_PATH, err, sizeof(err));
  if (st != CT_OK) fprintf(stderr, "load: %s\n", err);
  CT_CHECK(st == CT_OK);
  CT_CHECK(table.loaded == 1);
  // spot checks against the file: first row, Free at 50 %, VeryFast at 100 %
  CT_CHECK_NEAR(table.mean[0][CT_GD_HIP_FLEX][0], 30.195, 1e-12);
  CT_CHECK_NEAR(table.sd[0][CT_GD_PELVIS_ROT][0], 4.704, 1e-12);
  CT_CHECK_NEAR(table.mean[2][CT_GD_KNEE_FLEX][25], 11.642, 1e-12);
  CT_CHECK_NEAR(table.mean[2][CT_GD_PELVIS_ROT][25], -4.379, 1e-12);
  CT_CHECK_NEAR(table.mean[4][CT_GD_HIP_FLEX][50], 42.605, 1e-12);
  CT_CHECK(strcmp(ct_gaitdata_curve_column(CT_GD_ANKLE_DORSI), "ankle_dorsi_mean") == 0);
  CT_CHECK(ct_gaitdata_curve_column(CT_GD_NCURVE) == NULL);
}

// at a bin's own v*, the pose at the sample phases is the table's means
static void test_bins_exact(void) {
  ct_gaitdata coach;
  ct_gait_pose pose;
  char err[512] = "";
  double worst = 0.0;
  for (int b = 0; b < CT_GAITDATA_NBIN; b++) {
    ct_gaitdata_def def = def_at_vstar(ct_gaitdata_bins[b].vstar);
    ct_gaitdata_summary sum;
    ct_status st = ct_gaitdata_init(&coach, &table, &def, err, sizeof(err));
    if (st != CT_OK) fprintf(stderr, "bin %d: %s\n", b, err);
    CT_CHECK(st == CT_OK);
    if (st != CT_OK) continue;
    ct_gaitdata_summarize(&coach, &sum);
    CT_CHECK_NEAR(sum.vstar, ct_gaitdata_bins[b].vstar, 1e-12);
    CT_CHECK_NEAR(sum.toe_off, ct_gaitdata_bins[b].toe_off, 1e-12);
    CT_CHECK_NEAR(sum.step_length, ct_gaitdata_bins[b].step * def.leg_length, 1e-12);
    CT_CHECK_NEAR(sum.cycle_duration, 2.0 * sum.step_length / def.speed, 1e-12);
    // the study's fit agrees with its bins within 2 %
    CT_CHECK(fabs(sum.step_fit / sum.step_length - 1.0) < 0.02);
    for (int k = 0; k < CT_GAITDATA_NKNOT; k++) {
      int kl = (k + CT_GAITDATA_NKNOT / 2) % CT_GAITDATA_NKNOT;  // left leg half a cycle on
      double expect[9], got[9];
      ct_gaitdata_pose(&coach, (k / 50.0) * sum.cycle_duration, &pose);
      expect[0] = table.mean[b][CT_GD_HIP_FLEX][k] * DEG;
      expect[1] = table.mean[b][CT_GD_KNEE_FLEX][k] * DEG;
      expect[2] = table.mean[b][CT_GD_ANKLE_DORSI][k] * DEG;
      expect[3] = table.mean[b][CT_GD_HIP_FLEX][kl] * DEG;
      expect[4] = table.mean[b][CT_GD_KNEE_FLEX][kl] * DEG;
      expect[5] = table.mean[b][CT_GD_ANKLE_DORSI][kl] * DEG;
      expect[6] = table.mean[b][CT_GD_PELVIS_TILT][k] * DEG;
      expect[7] = -table.mean[b][CT_GD_PELVIS_OBLIQ][k] * DEG;
      expect[8] = -table.mean[b][CT_GD_PELVIS_ROT][k] * DEG;
      got[0] = pose.hip_flex[CT_RIGHT];
      got[1] = pose.knee_flex[CT_RIGHT];
      got[2] = pose.ankle_flex[CT_RIGHT];
      got[3] = pose.hip_flex[CT_LEFT];
      got[4] = pose.knee_flex[CT_LEFT];
      got[5] = pose.ankle_flex[CT_LEFT];
      got[6] = pose.pelvis_tilt;
      got[7] = pose.pelvis_list;
      got[8] = pose.pelvis_torsion;
      for (int i = 0; i < 9; i++) {
        double e = fabs(got[i] - expect[i]);
        if (e > worst) worst = e;
        CT_CHECK_NEAR(got[i], expect[i], 1e-9);
      }
      CT_CHECK_NEAR(pose.trunk_tilt, -pose.pelvis_tilt, 0.0);
      CT_CHECK_NEAR(pose.phase, k / 50.0, 1e-12);
    }
  }
  printf("bins: worst |pose - table mean| at the sample phases = %.3g rad\n", worst);
}

// between two bins, every sample lies between the bins' values at the same phase
static void test_between_bins(void) {
  ct_gaitdata coach;
  ct_gait_pose pose;
  char err[512] = "";
  const double fr[3] = {0.25, 0.5, 0.8};
  for (int b = 0; b + 1 < CT_GAITDATA_NBIN; b++) {
    for (int j = 0; j < 3; j++) {
      double v = ct_gaitdata_bins[b].vstar +
                 fr[j] * (ct_gaitdata_bins[b + 1].vstar - ct_gaitdata_bins[b].vstar);
      ct_gaitdata_def def = def_at_vstar(v);
      ct_gaitdata_summary sum;
      int outside = 0;
      CT_CHECK(ct_gaitdata_init(&coach, &table, &def, err, sizeof(err)) == CT_OK);
      ct_gaitdata_summarize(&coach, &sum);
      CT_CHECK(sum.toe_off <= ct_gaitdata_bins[b].toe_off);
      CT_CHECK(sum.toe_off >= ct_gaitdata_bins[b + 1].toe_off);
      CT_CHECK(sum.step_length > ct_gaitdata_bins[b].step * def.leg_length);
      CT_CHECK(sum.step_length < ct_gaitdata_bins[b + 1].step * def.leg_length);
      for (int k = 0; k < CT_GAITDATA_NKNOT; k++) {
        double got[CT_GD_NCURVE];
        ct_gaitdata_pose(&coach, (k / 50.0) * sum.cycle_duration, &pose);
        got[CT_GD_HIP_FLEX] = pose.hip_flex[CT_RIGHT];
        got[CT_GD_KNEE_FLEX] = pose.knee_flex[CT_RIGHT];
        got[CT_GD_ANKLE_DORSI] = pose.ankle_flex[CT_RIGHT];
        got[CT_GD_PELVIS_TILT] = pose.pelvis_tilt;
        got[CT_GD_PELVIS_OBLIQ] = -pose.pelvis_list;
        got[CT_GD_PELVIS_ROT] = -pose.pelvis_torsion;
        for (int c = 0; c < CT_GD_NCURVE; c++) {
          double a = table.mean[b][c][k] * DEG, z = table.mean[b + 1][c][k] * DEG;
          double lo = a < z ? a : z, hi = a < z ? z : a;
          if (got[c] < lo - 1e-12 || got[c] > hi + 1e-12) outside++;
          // and exactly at the linear blend
          CT_CHECK_NEAR(got[c], a + fr[j] * (z - a), 1e-9);
        }
      }
      CT_CHECK(outside == 0);
    }
  }
}

// continuity and periodicity across the phase wrap, at a few speeds
static void test_wrap(void) {
  ct_gaitdata coach;
  ct_gait_pose p0, p1, pa, pb;
  char err[512] = "";
  const double speeds[4] = {0.6, 1.0, 1.4, 1.9};
  double worst_jump = 0.0, worst_period = 0.0;
  for (int i = 0; i < 4; i++) {
    ct_gaitdata_def def = ct_default_gaitdata_def();
    double dc, eps;
    def.speed = speeds[i];
    CT_CHECK(ct_gaitdata_init(&coach, &table, &def, err, sizeof(err)) == CT_OK);
    dc = coach.cycle_duration;
    eps = 1e-7 * dc;
    // just before and just after the 3rd heel strike
    ct_gaitdata_pose(&coach, 3.0 * dc - eps, &pa);
    ct_gaitdata_pose(&coach, 3.0 * dc + eps, &pb);
    // one period apart (and a negative time)
    ct_gaitdata_pose(&coach, 0.37 * dc, &p0);
    ct_gaitdata_pose(&coach, -4.63 * dc, &p1);
    {
      double jumps[6] = {pa.hip_flex[0] - pb.hip_flex[0], pa.knee_flex[0] - pb.knee_flex[0],
                         pa.ankle_flex[0] - pb.ankle_flex[0], pa.pelvis_tilt - pb.pelvis_tilt,
                         pa.pelvis_list - pb.pelvis_list,
                         pa.pelvis_torsion - pb.pelvis_torsion};
      double per[4] = {p0.hip_flex[1] - p1.hip_flex[1], p0.knee_flex[0] - p1.knee_flex[0],
                       p0.ankle_flex[1] - p1.ankle_flex[1],
                       p0.pelvis_torsion - p1.pelvis_torsion};
      for (int j = 0; j < 6; j++) {
        if (fabs(jumps[j]) > worst_jump) worst_jump = fabs(jumps[j]);
        CT_CHECK(fabs(jumps[j]) < 1e-5);
      }
      for (int j = 0; j < 4; j++) {
        if (fabs(per[j]) > worst_period) worst_period = fabs(per[j]);
        CT_CHECK(fabs(per[j]) < 1e-9);
      }
    }
    CT_CHECK(pa.phase > 0.999999 && pa.phase < 1.0);
    CT_CHECK(pb.phase >= 0.0 && pb.phase < 1e-6);
    // the progression is the mean speed only
    CT_CHECK_NEAR(pb.pelvis_pos[0], def.speed * (3.0 * dc + eps), 1e-12);
    CT_CHECK(pb.pelvis_pos[1] == 0.0 && pb.pelvis_pos[2] == 0.0);
    CT_CHECK(pb.hip_abd[0] == 0.0 && pb.toe_flex[1] == 0.0 && pb.elbow_flex[0] == 0.0);
  }
  printf("wrap: worst jump across heel strike (dt = 2e-7 cycle) = %.3g rad, worst period "
         "mismatch = %.3g rad\n", worst_jump, worst_period);
}

// the default coach: global parameters at 1.4 m/s
static void test_cadence(void) {
  ct_gaitdata coach;
  ct_gaitdata_summary s;
  ct_gaitdata_def def = ct_default_gaitdata_def();
  char err[512] = "";
  CT_CHECK(ct_gaitdata_init(&coach, &table, &def, err, sizeof(err)) == CT_OK);
  ct_gaitdata_summarize(&coach, &s);
  printf("default (speed %.2f m/s, L %.5f m): v* %.4f, bins %s-%s w %.3f, step %.4f m (fit "
         "%.4f m), cycle %.4f m in %.4f s, cadence %.1f steps/min, toe-off %.1f %%\n",
         s.speed, s.leg_length, s.vstar, ct_gaitdata_bins[coach.bin_lo].name,
         ct_gaitdata_bins[coach.bin_lo + 1].name, coach.bin_w, s.step_length, s.step_fit,
         s.cycle_length, s.cycle_duration, s.cadence, 100.0 * s.toe_off);
  CT_CHECK(s.cadence > 100.0 && s.cadence < 140.0);
  CT_CHECK(s.step_length > 0.6 && s.step_length < 0.8);
  CT_CHECK(s.toe_off > 0.58 && s.toe_off < 0.59);
  CT_CHECK_NEAR(s.cadence, 60.0 * s.speed / s.step_length, 1e-9);
}

// personification: hip and ankle about the cycle mean, knee above the cycle minimum
static void test_gains(void) {
  ct_gaitdata c1, c0, c2;
  ct_gait_pose p1, p0, p2;
  ct_gaitdata_def def = ct_default_gaitdata_def();
  char err[512] = "";
  CT_CHECK(ct_gaitdata_init(&c1, &table, &def, err, sizeof(err)) == CT_OK);
  def.hip_gain = 0.0;
  def.knee_gain = 2.0;
  CT_CHECK(ct_gaitdata_init(&c0, &table, &def, err, sizeof(err)) == CT_OK);
  def.hip_gain = 2.0;
  def.knee_gain = 1.0;
  def.ankle_gain = 0.5;
  CT_CHECK(ct_gaitdata_init(&c2, &table, &def, err, sizeof(err)) == CT_OK);
  for (int i = 0; i < 7; i++) {
    double t = 0.13 * i;
    double mh = c1.curve_mean[CT_GD_HIP_FLEX], mk = c1.curve_min[CT_GD_KNEE_FLEX];
    double ma = c1.curve_mean[CT_GD_ANKLE_DORSI];
    ct_gaitdata_pose(&c1, t, &p1);
    ct_gaitdata_pose(&c0, t, &p0);
    ct_gaitdata_pose(&c2, t, &p2);
    CT_CHECK_NEAR(p0.hip_flex[1], mh, 1e-12);
    CT_CHECK_NEAR(p0.knee_flex[0] - mk, 2.0 * (p1.knee_flex[0] - mk), 1e-12);
    CT_CHECK_NEAR(p2.hip_flex[0] - mh, 2.0 * (p1.hip_flex[0] - mh), 1e-12);
    CT_CHECK_NEAR(p2.ankle_flex[1] - ma, 0.5 * (p1.ankle_flex[1] - ma), 1e-12);
    CT_CHECK_NEAR(p2.pelvis_tilt, p1.pelvis_tilt, 0.0);
    // knee gain 2 keeps the knee flexed: never below its cycle minimum
    CT_CHECK(p0.knee_flex[0] >= mk - 1e-12 && p0.knee_flex[1] >= mk - 1e-12);
  }
  // the minimum is the curve's (sampled finely)
  {
    double lo = INFINITY;
    for (int i = 0; i < 1000; i++) {
      double v = ctu_pchip_eval(&c1.curve[CT_GD_KNEE_FLEX], i / 1000.0);
      if (v < lo) lo = v;
    }
    CT_CHECK(lo >= c1.curve_min[CT_GD_KNEE_FLEX] - 1e-12);
    CT_CHECK(c1.curve_min[CT_GD_KNEE_FLEX] > 0.0);
  }
}

// ---------------------------------------------------------------- refusals
static void test_range(void) {
  ct_gaitdata coach;
  ct_gaitdata_def def = ct_default_gaitdata_def();
  char err[512] = "";
  const double bad[4] = {0.3, 2.5, -1.0, NAN};
  for (int i = 0; i < 4; i++) {
    def.speed = bad[i];
    err[0] = '\0';
    CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_ERR_RANGE);
    CT_CHECK(strstr(err, "speed") != NULL);
    CT_CHECK(strstr(err, "m/s") != NULL);
    err[0] = '\0';
    CT_CHECK(ct_gaitdata_init(&coach, &table, &def, err, sizeof(err)) == CT_ERR_RANGE);
    CT_CHECK(strstr(err, "speed") != NULL);
    if (i == 0) printf("refused: %s\n", err);
  }
  // the range for the default L: [0.172, 0.694] sqrt(9.81 * 0.85925) = [0.499, 2.015] m/s
  def.speed = 0.49;
  CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_ERR_RANGE);
  CT_CHECK(strstr(err, "0.499") != NULL && strstr(err, "2.015") != NULL);
  def.speed = 0.50;
  CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_OK);
  def.speed = 2.01;
  CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_OK);
  def.speed = 2.02;
  CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_ERR_RANGE);
  // other fields
  def = ct_default_gaitdata_def();
  def.knee_gain = 3.0;
  CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_ERR_RANGE);
  CT_CHECK(strstr(err, "knee_gain") != NULL);
  def = ct_default_gaitdata_def();
  def.leg_length = 0.0;
  CT_CHECK(ct_gaitdata_check(&def, err, sizeof(err)) == CT_ERR_RANGE);
  CT_CHECK(strstr(err, "leg_length") != NULL);
  // an unloaded table
  {
    static ct_gaitdata_table empty;
    def = ct_default_gaitdata_def();
    CT_CHECK(ct_gaitdata_init(&coach, &empty, &def, err, sizeof(err)) == CT_ERR_ARG);
  }
}

// expect a load failure whose message names the file, a line and a word
static void expect_fail(const char* path, ct_status want, const char* line_tag,
                        const char* word) {
  static ct_gaitdata_table t;
  char err[512] = "";
  ct_status st = ct_gaitdata_load(&t, path, err, sizeof(err));
  printf("corrupt: %s\n", err);
  CT_CHECK(st == want);
  CT_CHECK(t.loaded == 0);
  CT_CHECK(strstr(err, path) != NULL);
  if (line_tag) CT_CHECK(strstr(err, line_tag) != NULL);
  if (word) CT_CHECK(strstr(err, word) != NULL);
}

static void test_corrupt(void) {
  const char* path = CT_BINARY_DIR "/tests/test_gaitdata_corrupt.csv";
  char row[LINE_SZ];
  if (!read_lines()) {
    CT_CHECK(!"cannot read the CSV");
    return;
  }
  CT_CHECK(nlines == 257);

  // a missing column (knee_flex_sd, field 5, dropped from every line): reported at the header
  write_variant(path, 0, 0, NULL, 5);
  expect_fail(path, CT_ERR_CONFIG, ":2:", "knee_flex_sd");

  // a non-number: Free at 40 % (line 125), knee_flex_mean (column 5)
  CT_CHECK(strncmp(lines[124], "Free,40,", 8) == 0);
  replace_field(row, sizeof(row), lines[124], 4, "1.2.3");
  write_variant(path, 0, 125, row, -1);
  expect_fail(path, CT_ERR_CONFIG, ":125:", "knee_flex_mean");
  expect_fail(path, CT_ERR_CONFIG, "column 5", "1.2.3");

  // a missing phase: Free at 36 % (line 123) dropped; reported at Free's last row, now 154
  CT_CHECK(strncmp(lines[122], "Free,36,", 8) == 0);
  write_variant(path, 123, 0, NULL, -1);
  expect_fail(path, CT_ERR_CONFIG, ":154:", "pct_cycle 36");

  // a duplicated row (Slow 0 % written over Slow 2 %, line 55)
  write_variant(path, 0, 55, lines[53], -1);
  expect_fail(path, CT_ERR_CONFIG, ":55:", "Slow");

  // a phase off the grid and a short row
  write_variant(path, 0, 60, "Slow,13,1,1,1,1,1,1,1,1,1,1,1,1\n", -1);
  expect_fail(path, CT_ERR_CONFIG, ":60:", "pct_cycle");
  write_variant(path, 0, 61, "Slow,14,1,1\n", -1);
  expect_fail(path, CT_ERR_CONFIG, ":61:", "fields");

  // an unknown group
  write_variant(path, 0, 200, "Running,0,1,1,1,1,1,1,1,1,1,1,1,1\n", -1);
  expect_fail(path, CT_ERR_CONFIG, ":200:", "Running");

  // no header at all, and no file
  {
    FILE* f = fopen(path, "w");
    if (f) {
      fputs("# only a comment\n", f);
      fclose(f);
    }
  }
  expect_fail(path, CT_ERR_CONFIG, ":1:", "header");
  remove(path);
  expect_fail(path, CT_ERR_IO, NULL, "cannot open");
}

int main(void) {
  test_load();
  if (table.loaded) {
    test_bins_exact();
    test_between_bins();
    test_wrap();
    test_cadence();
    test_gains();
    test_range();
  }
  test_corrupt();
  return ct_test_finish("test_gaitdata");
}
