#define _POSIX_C_SOURCE 200809L  // fileno, fstat
// ct_gaitdata.c: the normative gait-data coach (ct_gaitdata.h, docs/coach-gaitdata.md).
#include "ct/motion/ct_gaitdata.h"

#include "ct/base/ct_clock.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define GD_DEG2RAD (CT_PI / 180.0)
#define GD_LINE_MAX 2048     // longest accepted CSV line, characters
#define GD_FIELD_MAX 64      // most fields in one CSV line
#define GD_VSTAR_TOL 1e-9    // relative rounding tolerance at the ends of the v* range

// ---------------------------------------------------------------- constants of the study
// Schwartz, Rozumalski, Trost, "The effect of walking speed on the gait of typically developing
// children", J Biomech 41:1639-1650 (2008): mean dimensionless speed v* = v / sqrt(g L) of each
// group, toe-off in % of the cycle, dimensionless step length step / L (the study fits
// step / L = 1.085 v*^0.427 through them). Values as in shared/docs/walking-model.md.
const ct_gaitdata_bin ct_gaitdata_bins[CT_GAITDATA_NBIN] = {
  {"VerySlow", 0.172, 0.68, 0.510},
  {"Slow",     0.290, 0.62, 0.640},
  {"Free",     0.429, 0.59, 0.760},
  {"Fast",     0.560, 0.58, 0.850},
  {"VeryFast", 0.694, 0.56, 0.922},
};

// the study's power-law fit of the step length
#define GD_STEP_FIT_A 1.085
#define GD_STEP_FIT_B 0.427

static const char* const gd_mean_cols[CT_GD_NCURVE] = {
  "hip_flex_mean", "knee_flex_mean", "ankle_dorsi_mean",
  "pelvis_tilt_ant_mean", "pelvis_obliq_up_mean", "pelvis_rot_int_mean",
};
static const char* const gd_sd_cols[CT_GD_NCURVE] = {
  "hip_flex_sd", "knee_flex_sd", "ankle_dorsi_sd",
  "pelvis_tilt_ant_sd", "pelvis_obliq_up_sd", "pelvis_rot_int_sd",
};

const char* ct_gaitdata_curve_column(int curve) {
  if (curve < 0 || curve >= CT_GD_NCURVE) return NULL;
  return gd_mean_cols[curve];
}

// printf into the caller's error buffer (which may be absent)
static void gd_err(char* err, int err_sz, const char* fmt, ...) {
  va_list ap;
  if (!err || err_sz <= 0) return;
  va_start(ap, fmt);
  vsnprintf(err, (size_t)err_sz, fmt, ap);
  va_end(ap);
}

// ---------------------------------------------------------------- CSV parsing
// split a line in place at commas, trimming blanks around each field; returns the count or -1
// when there are more than max fields
static int gd_split(char* line, char** fields, int max) {
  int n = 0;
  char* p = line;
  for (;;) {
    char* start = p;
    char* end;
    int more;
    while (*p && *p != ',') p++;
    end = p;
    while (*start == ' ' || *start == '\t') start++;
    while (end > start && (end[-1] == ' ' || end[-1] == '\t')) end--;
    if (n >= max) return -1;
    fields[n++] = start;
    more = (*p == ',');
    *end = '\0';
    if (!more) break;
    p++;
  }
  return n;
}

// a whole field as a finite number
static int gd_number(const char* s, double* v) {
  char* end;
  if (!*s) return 0;
  errno = 0;
  *v = strtod(s, &end);
  if (errno != 0 || *end != '\0' || !isfinite(*v)) return 0;
  return 1;
}

static int gd_find_bin(const char* name) {
  for (int b = 0; b < CT_GAITDATA_NBIN; b++)
    if (strcmp(name, ct_gaitdata_bins[b].name) == 0) return b;
  return -1;
}

// column indices found in the header
typedef struct gd_header_ {
  int nfield;
  int group, pct;
  int mean[CT_GD_NCURVE], sd[CT_GD_NCURVE];
} gd_header;

// find a named column; -1 if absent, -2 if present twice
static int gd_column(char** fields, int n, const char* name) {
  int found = -1;
  for (int i = 0; i < n; i++) {
    if (strcmp(fields[i], name) == 0) {
      if (found >= 0) return -2;
      found = i;
    }
  }
  return found;
}

static ct_status gd_parse_header(gd_header* h, char** fields, int n, const char* path,
                                 int lineno, char* err, int err_sz) {
  const char* names[2 + 2 * CT_GD_NCURVE];
  int* slots[2 + 2 * CT_GD_NCURVE];
  int k = 0;
  names[k] = "speed_group";
  slots[k++] = &h->group;
  names[k] = "pct_cycle";
  slots[k++] = &h->pct;
  for (int c = 0; c < CT_GD_NCURVE; c++) {
    names[k] = gd_mean_cols[c];
    slots[k++] = &h->mean[c];
    names[k] = gd_sd_cols[c];
    slots[k++] = &h->sd[c];
  }
  h->nfield = n;
  for (int i = 0; i < k; i++) {
    int col = gd_column(fields, n, names[i]);
    if (col == -1) {
      gd_err(err, err_sz, "%s:%d: header lacks the column '%s'", path, lineno, names[i]);
      return CT_ERR_CONFIG;
    }
    if (col == -2) {
      gd_err(err, err_sz, "%s:%d: header holds the column '%s' twice", path, lineno, names[i]);
      return CT_ERR_CONFIG;
    }
    *slots[i] = col;
  }
  return CT_OK;
}

// one data row into the table; seen[b][k] counts the rows of bin b at phase 2k %, last[b] is
// the line of the last row of bin b
static ct_status gd_parse_row(ct_gaitdata_table* t, const gd_header* h, char** fields, int n,
                              int seen[CT_GAITDATA_NBIN][CT_GAITDATA_NPHASE],
                              int last[CT_GAITDATA_NBIN], const char* path, int lineno,
                              char* err, int err_sz) {
  int b, k;
  double pct;
  if (n != h->nfield) {
    gd_err(err, err_sz, "%s:%d: %d fields, the header has %d", path, lineno, n, h->nfield);
    return CT_ERR_CONFIG;
  }

  // speed group
  b = gd_find_bin(fields[h->group]);
  if (b < 0) {
    gd_err(err, err_sz,
           "%s:%d: column %d (speed_group): unknown group '%s' (expected VerySlow, Slow, "
           "Free, Fast or VeryFast)", path, lineno, h->group + 1, fields[h->group]);
    return CT_ERR_CONFIG;
  }

  // phase: one of 0, 2, ..., 100
  if (!gd_number(fields[h->pct], &pct)) {
    gd_err(err, err_sz, "%s:%d: column %d (pct_cycle): '%s' is not a number", path, lineno,
           h->pct + 1, fields[h->pct]);
    return CT_ERR_CONFIG;
  }
  k = (int)lround(pct / 2.0);
  if (k < 0 || k >= CT_GAITDATA_NPHASE || fabs(pct - 2.0 * k) > 1e-9) {
    gd_err(err, err_sz, "%s:%d: column %d (pct_cycle): %s is not one of 0, 2, ..., 100", path,
           lineno, h->pct + 1, fields[h->pct]);
    return CT_ERR_CONFIG;
  }
  if (seen[b][k]) {
    gd_err(err, err_sz, "%s:%d: second row of group '%s' at pct_cycle %d (first on line %d)",
           path, lineno, ct_gaitdata_bins[b].name, 2 * k, seen[b][k]);
    return CT_ERR_CONFIG;
  }
  seen[b][k] = lineno;
  last[b] = lineno;

  // means and SDs, degrees
  for (int c = 0; c < CT_GD_NCURVE; c++) {
    int cols[2] = {h->mean[c], h->sd[c]};
    const char* names[2] = {gd_mean_cols[c], gd_sd_cols[c]};
    for (int j = 0; j < 2; j++) {
      double v;
      const char* s = fields[cols[j]];
      if (!gd_number(s, &v)) {
        gd_err(err, err_sz, "%s:%d: column %d (%s): '%s' is not a number", path, lineno,
               cols[j] + 1, names[j], s);
        return CT_ERR_CONFIG;
      }
      if (j == 0 && fabs(v) > 180.0) {
        gd_err(err, err_sz, "%s:%d: column %d (%s): %s deg is outside [-180, 180]", path,
               lineno, cols[j] + 1, names[j], s);
        return CT_ERR_CONFIG;
      }
      if (j == 1 && v < 0.0) {
        gd_err(err, err_sz, "%s:%d: column %d (%s): negative SD %s", path, lineno, cols[j] + 1,
               names[j], s);
        return CT_ERR_CONFIG;
      }
      if (j == 0)
        t->mean[b][c][k] = v;
      else
        t->sd[b][c][k] = v;
    }
  }
  return CT_OK;
}

ct_status ct_gaitdata_load(ct_gaitdata_table* table, const char* csv_path, char* err,
                           int err_sz) {
  FILE* f;
  char line[GD_LINE_MAX];
  char* fields[GD_FIELD_MAX];
  gd_header h;
  int have_header = 0, lineno = 0;
  int seen[CT_GAITDATA_NBIN][CT_GAITDATA_NPHASE];
  int last[CT_GAITDATA_NBIN];
  ct_status st = CT_OK;

  if (!table || !csv_path) {
    gd_err(err, err_sz, "ct_gaitdata_load: NULL argument");
    return CT_ERR_ARG;
  }
  memset(table, 0, sizeof(*table));
  memset(seen, 0, sizeof(seen));
  memset(last, 0, sizeof(last));
  memset(&h, 0, sizeof(h));
  f = fopen(csv_path, "r");
  if (!f) {
    gd_err(err, err_sz, "%s: cannot open: %s", csv_path, strerror(errno));
    return CT_ERR_IO;
  }
  {  // a directory opens; reading it fails, which would read as a line's read error
    struct stat fs;
    if (fstat(fileno(f), &fs) == 0 && S_ISDIR(fs.st_mode)) {
      gd_err(err, err_sz, "%s: cannot read: is a directory", csv_path);
      fclose(f);
      return CT_ERR_IO;
    }
  }

  // line by line: comments, the header, then the rows
  while (fgets(line, sizeof(line), f)) {
    size_t len = strlen(line);
    int n;
    lineno++;
    if (len > 0 && line[len - 1] == '\n') {
      line[--len] = '\0';
    } else if (!feof(f)) {
      gd_err(err, err_sz, "%s:%d: line longer than %d characters", csv_path, lineno,
             GD_LINE_MAX - 2);
      st = CT_ERR_CONFIG;
      break;
    }
    if (len > 0 && line[len - 1] == '\r') line[--len] = '\0';
    if (line[0] == '#') continue;
    if (strspn(line, " \t") == len) continue;
    n = gd_split(line, fields, GD_FIELD_MAX);
    if (n < 0) {
      gd_err(err, err_sz, "%s:%d: more than %d fields", csv_path, lineno, GD_FIELD_MAX);
      st = CT_ERR_CONFIG;
      break;
    }
    if (!have_header) {
      st = gd_parse_header(&h, fields, n, csv_path, lineno, err, err_sz);
      if (st != CT_OK) break;
      have_header = 1;
      continue;
    }
    st = gd_parse_row(table, &h, fields, n, seen, last, csv_path, lineno, err, err_sz);
    if (st != CT_OK) break;
  }
  if (st == CT_OK && ferror(f)) {
    gd_err(err, err_sz, "%s:%d: cannot read: %s", csv_path, lineno + 1, strerror(errno));
    st = CT_ERR_IO;
  }
  fclose(f);
  if (st != CT_OK) return st;
  if (!have_header) {
    gd_err(err, err_sz, "%s:%d: no header line (only comments or nothing)", csv_path, lineno);
    return CT_ERR_CONFIG;
  }

  // completeness: every group, every phase (reported at the group's last row)
  for (int b = 0; b < CT_GAITDATA_NBIN; b++) {
    for (int k = 0; k < CT_GAITDATA_NPHASE; k++) {
      if (seen[b][k]) continue;
      if (last[b])
        gd_err(err, err_sz,
               "%s:%d: group '%s' (last row on this line) lacks the row at pct_cycle %d",
               csv_path, last[b], ct_gaitdata_bins[b].name, 2 * k);
      else
        gd_err(err, err_sz, "%s:%d: end of file: no row of group '%s'", csv_path, lineno,
               ct_gaitdata_bins[b].name);
      return CT_ERR_CONFIG;
    }
  }
  snprintf(table->path, sizeof(table->path), "%s", csv_path);
  table->loaded = 1;
  return CT_OK;
}

// ---------------------------------------------------------------- definition
ct_gaitdata_def ct_default_gaitdata_def(void) {
  ct_gaitdata_def def;
  def.speed = 1.4;
  def.leg_length = CT_GAIT_HT_RATIO * 1.75;   // Ht of shared/docs/walking-model.md, H = 1.75 m
  def.g = 9.81;
  def.hip_gain = 1.0;
  def.knee_gain = 1.0;
  def.ankle_gain = 1.0;
  return def;
}

// NaN fails every comparison, so it is refused too
static int gd_in(double v, double lo, double hi) {
  return v >= lo && v <= hi;
}

ct_status ct_gaitdata_check(const ct_gaitdata_def* def, char* err, int err_sz) {
  double vmin, vmax, scale, vstar;
  const double* gains[3];
  const char* gain_names[3] = {"hip_gain", "knee_gain", "ankle_gain"};
  if (!def) {
    gd_err(err, err_sz, "gaitdata: NULL definition");
    return CT_ERR_ARG;
  }
  if (!gd_in(def->leg_length, 0.3, 1.5)) {
    gd_err(err, err_sz, "gaitdata: leg_length %g m outside [0.3, 1.5]", def->leg_length);
    return CT_ERR_RANGE;
  }
  if (!gd_in(def->g, 1.0, 30.0)) {
    gd_err(err, err_sz, "gaitdata: g %g m/s^2 outside [1, 30]", def->g);
    return CT_ERR_RANGE;
  }

  // the speed, as v*, must lie inside the bins of the data
  scale = sqrt(def->g * def->leg_length);
  vmin = ct_gaitdata_bins[0].vstar * scale;
  vmax = ct_gaitdata_bins[CT_GAITDATA_NBIN - 1].vstar * scale;
  vstar = def->speed / scale;
  if (!gd_in(vstar, ct_gaitdata_bins[0].vstar * (1.0 - GD_VSTAR_TOL),
             ct_gaitdata_bins[CT_GAITDATA_NBIN - 1].vstar * (1.0 + GD_VSTAR_TOL))) {
    gd_err(err, err_sz,
           "gaitdata: speed %g m/s (v* = %.4g) outside the data's range v* in [%.3f, %.3f], "
           "i.e. [%.3f, %.3f] m/s for leg_length %g m (no extrapolation)",
           def->speed, vstar, ct_gaitdata_bins[0].vstar,
           ct_gaitdata_bins[CT_GAITDATA_NBIN - 1].vstar, vmin, vmax, def->leg_length);
    return CT_ERR_RANGE;
  }

  // personification gains
  gains[0] = &def->hip_gain;
  gains[1] = &def->knee_gain;
  gains[2] = &def->ankle_gain;
  for (int i = 0; i < 3; i++) {
    if (!gd_in(*gains[i], 0.0, 2.0)) {
      gd_err(err, err_sz, "gaitdata: %s %g outside [0, 2]", gain_names[i], *gains[i]);
      return CT_ERR_RANGE;
    }
  }
  return CT_OK;
}

// ---------------------------------------------------------------- the coach
ct_status ct_gaitdata_init(ct_gaitdata* coach, const ct_gaitdata_table* table,
                           const ct_gaitdata_def* def, char* err, int err_sz) {
  const ct_gaitdata_bin* bins = ct_gaitdata_bins;
  double x[CT_GAITDATA_NKNOT], y[CT_GAITDATA_NKNOT];
  double vstar, w;
  int lo;
  ct_status st;

  if (!coach || !table || !def) {
    gd_err(err, err_sz, "ct_gaitdata_init: NULL argument");
    return CT_ERR_ARG;
  }
  if (!table->loaded) {
    gd_err(err, err_sz, "ct_gaitdata_init: the table is not loaded");
    return CT_ERR_ARG;
  }
  st = ct_gaitdata_check(def, err, err_sz);
  if (st != CT_OK) return st;
  memset(coach, 0, sizeof(*coach));
  coach->def = *def;

  // neighbouring bins and the weight of the upper one, linear in v* (clamped against the
  // rounding tolerance of the check)
  vstar = def->speed / sqrt(def->g * def->leg_length);
  if (vstar < bins[0].vstar) vstar = bins[0].vstar;
  if (vstar > bins[CT_GAITDATA_NBIN - 1].vstar) vstar = bins[CT_GAITDATA_NBIN - 1].vstar;
  lo = 0;
  while (lo < CT_GAITDATA_NBIN - 2 && vstar > bins[lo + 1].vstar) lo++;
  w = (vstar - bins[lo].vstar) / (bins[lo + 1].vstar - bins[lo].vstar);
  if (w < 0.0) w = 0.0;
  if (w > 1.0) w = 1.0;
  coach->vstar = vstar;
  coach->bin_lo = lo;
  coach->bin_w = w;

  // global parameters: toe-off and step length linear in v* too
  coach->toe_off = (1.0 - w) * bins[lo].toe_off + w * bins[lo + 1].toe_off;
  coach->step_length = ((1.0 - w) * bins[lo].step + w * bins[lo + 1].step) * def->leg_length;
  coach->cycle_length = 2.0 * coach->step_length;
  coach->cycle_duration = coach->cycle_length / def->speed;

  // curves: blend the two bins sample by sample (the 100 % sample is dropped), radians,
  // periodic PCHIP in the phase
  for (int k = 0; k < CT_GAITDATA_NKNOT; k++) x[k] = k / (double)CT_GAITDATA_NKNOT;
  for (int c = 0; c < CT_GD_NCURVE; c++) {
    double sum = 0.0, mn = INFINITY;
    for (int k = 0; k < CT_GAITDATA_NKNOT; k++) {
      double deg = (1.0 - w) * table->mean[lo][c][k] + w * table->mean[lo + 1][c][k];
      y[k] = deg * GD_DEG2RAD;
      sum += y[k];
      if (y[k] < mn) mn = y[k];
    }
    coach->curve_mean[c] = sum / CT_GAITDATA_NKNOT;
    coach->curve_min[c] = mn;
    st = ctu_pchip_init_periodic(&coach->curve[c], x, y, CT_GAITDATA_NKNOT);
    if (st != CT_OK) {
      gd_err(err, err_sz, "ct_gaitdata_init: periodic PCHIP of %s failed: %s",
             gd_mean_cols[c], ct_strerror(st));
      return st;
    }
  }
  return CT_OK;
}

// phase in [0,1)
static double gd_wrap(double p) {
  p -= floor(p);
  if (p >= 1.0 || p < 0.0) p = 0.0;   // rounding of p just below an integer
  return p;
}

// a curve at a phase, its excursion about a centre (cycle mean or minimum) scaled by gain
static double gd_eval(const ct_gaitdata* coach, int curve, double phase, double centre,
                      double gain) {
  double v = ctu_pchip_eval(&coach->curve[curve], phase);
  return centre + gain * (v - centre);
}

void ct_gaitdata_pose(const ct_gaitdata* coach, double t, ct_gait_pose* out) {
  const ct_gaitdata_def* def = &coach->def;
  double phase[2];
  memset(out, 0, sizeof(*out));
  phase[CT_RIGHT] = gd_wrap(t / coach->cycle_duration);
  phase[CT_LEFT] = gd_wrap(phase[CT_RIGHT] + 0.5);
  out->phase = phase[CT_RIGHT];

  // legs: the data's sagittal angles keep their signs (flexion +, dorsiflexion +); the gains
  // scale hip and ankle about their cycle means, the knee above its minimum (as ct_boulic)
  for (int s = 0; s < 2; s++) {
    out->hip_flex[s] = gd_eval(coach, CT_GD_HIP_FLEX, phase[s],
                               coach->curve_mean[CT_GD_HIP_FLEX], def->hip_gain);
    out->knee_flex[s] = gd_eval(coach, CT_GD_KNEE_FLEX, phase[s],
                                coach->curve_min[CT_GD_KNEE_FLEX], def->knee_gain);
    out->ankle_flex[s] = gd_eval(coach, CT_GD_ANKLE_DORSI, phase[s],
                                 coach->curve_mean[CT_GD_ANKLE_DORSI], def->ankle_gain);
  }

  // pelvis, right leg as the reference side: obliquity "right side up" is a negative rotation
  // about +x (pelvis_list > 0 lifts the left side); internal rotation "right side forward" is
  // a positive rotation about +z, which the encoding's rotz(-torsion) writes as torsion < 0
  out->pelvis_tilt = ctu_pchip_eval(&coach->curve[CT_GD_PELVIS_TILT], phase[CT_RIGHT]);
  out->pelvis_list = -ctu_pchip_eval(&coach->curve[CT_GD_PELVIS_OBLIQ], phase[CT_RIGHT]);
  out->pelvis_torsion = -ctu_pchip_eval(&coach->curve[CT_GD_PELVIS_ROT], phase[CT_RIGHT]);

  // the data has no trunk: keep it upright in the world
  out->trunk_tilt = -out->pelvis_tilt;

  // nor translations: mean progression only (the walker adds its pelvis height)
  out->pelvis_pos[0] = def->speed * t;
}

void ct_gaitdata_summarize(const ct_gaitdata* coach, ct_gaitdata_summary* out) {
  out->speed = coach->def.speed;
  out->leg_length = coach->def.leg_length;
  out->vstar = coach->vstar;
  out->cycle_duration = coach->cycle_duration;
  out->cycle_length = coach->cycle_length;
  out->step_length = coach->step_length;
  out->step_fit = GD_STEP_FIT_A * pow(coach->vstar, GD_STEP_FIT_B) * coach->def.leg_length;
  out->cadence = 120.0 / coach->cycle_duration;
  out->toe_off = coach->toe_off;
}
