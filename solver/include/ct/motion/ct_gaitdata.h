// ct_gaitdata.h: a measured walking COACH from normative gait data (Schwartz, Rozumalski and
// Trost, J Biomech 41:1639-1650, 2008): mean sagittal hip, knee and ankle angles and the three
// pelvis angles every 2 % of the cycle at five walking speeds, interpolated by dimensionless
// speed v* = v / sqrt(g L) and periodically in phase (PCHIP), evaluated at any continuous time
// into a ct_gait_pose. See docs/coach-gaitdata.md.
#ifndef CT_GAITDATA_H
#define CT_GAITDATA_H

#include "ct/motion/ct_gait_pose.h"
#include "ct/math/ct_pchip.h"
#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- the data set
#define CT_GAITDATA_NBIN   5    // speed groups
#define CT_GAITDATA_NPHASE 51   // samples per curve: 0, 2, ..., 100 % of the cycle
#define CT_GAITDATA_NKNOT  50   // periodic knots: the 100 % sample duplicates 0 % and is dropped

// the curves of the data set (one per joint angle; right leg, or the pelvis)
typedef enum ct_gaitdata_curve_ {
  CT_GD_HIP_FLEX = 0,     // femur relative to the pelvis, > 0 flexion
  CT_GD_KNEE_FLEX,        // > 0 flexion
  CT_GD_ANKLE_DORSI,      // > 0 dorsiflexion
  CT_GD_PELVIS_TILT,      // > 0 anterior tilt of the pelvis segment
  CT_GD_PELVIS_OBLIQ,     // > 0 the reference (right) side of the pelvis up
  CT_GD_PELVIS_ROT,       // > 0 internal: the reference (right) side of the pelvis forward
  CT_GD_NCURVE
} ct_gaitdata_curve;

// one speed group of the study (constants from Schwartz et al. 2008, Table 1 and the text, as
// summarised in shared/docs/walking-model.md, "A second, measured coach")
typedef struct ct_gaitdata_bin_ {
  const char* name;      // speed_group label in the CSV ("VerySlow" ... "VeryFast")
  double vstar;          // mean dimensionless speed v / sqrt(g L)
  double toe_off;        // toe-off, fraction of the cycle from heel strike
  double step;           // mean dimensionless step length, step / L
} ct_gaitdata_bin;

// The five groups, by increasing speed: VerySlow, Slow, Free, Fast, VeryFast.
extern const ct_gaitdata_bin ct_gaitdata_bins[CT_GAITDATA_NBIN];

// Name of a curve's mean column in the CSV ("hip_flex_mean", ...); the SD column is the same
// name with "_sd" for "_mean". NULL for an invalid index.
const char* ct_gaitdata_curve_column(int curve);

// The table of a loaded CSV. Degrees, as in the file.
typedef struct ct_gaitdata_table_ {
  double mean[CT_GAITDATA_NBIN][CT_GD_NCURVE][CT_GAITDATA_NPHASE];  // deg, [bin][curve][pct/2]
  double sd[CT_GAITDATA_NBIN][CT_GD_NCURVE][CT_GAITDATA_NPHASE];    // deg, inter-subject SD
  int loaded;            // 1 once ct_gaitdata_load has succeeded
  char path[256];        // the file it was read from (truncated if longer)
} ct_gaitdata_table;

// Read the CSV: '#' comment lines and blank lines skipped; the first other line is the header,
// which must hold the columns speed_group, pct_cycle and the mean and SD of every curve (found
// by name, any order, extra columns ignored); every row has as many fields as the header; every
// group has exactly one row per phase 0, 2, ..., 100. CT_ERR_IO if the file cannot be read,
// CT_ERR_CONFIG on malformed content, with "path:line: ..." (naming the column where it
// applies) in err.
ct_status ct_gaitdata_load(ct_gaitdata_table* table, const char* csv_path, char* err,
                           int err_sz);

// ---------------------------------------------------------------- the coach definition
typedef struct ct_gaitdata_def_ {
  double speed;          // walking speed, m/s; default 1.4; valid: v* = speed / sqrt(g L) in
                         // [0.172, 0.694], the range of the data (no extrapolation)
  double leg_length;     // leg length L, m; default 0.491 * 1.75 (hip height of the default
                         // walker); valid [0.3, 1.5]
  double g;              // gravity, m/s^2; default 9.81; valid [1, 30]
  double hip_gain;       // personification (as ct_boulic_def): hip flexion excursion about its
                         // cycle mean x this (both legs); default 1; valid [0, 2] (0 freezes
                         // the hip at the mean)
  double knee_gain;      // knee flexion excursion above its cycle minimum (the stance knee) x
                         // this, so the knee never hyperextends; default 1; valid [0, 2]
  double ankle_gain;     // ankle dorsiflexion excursion about its cycle mean x this; default 1;
                         // valid [0, 2]
} ct_gaitdata_def;

// Default definition: 1.4 m/s for the default 1.75 m walker.
ct_gaitdata_def ct_default_gaitdata_def(void);

// CT_OK, or CT_ERR_RANGE with a message naming the field into err (for the speed, the valid
// range in m/s for the given L and g).
ct_status ct_gaitdata_check(const ct_gaitdata_def* def, char* err, int err_sz);

// ---------------------------------------------------------------- the coach
typedef struct ct_gaitdata_ {
  ct_gaitdata_def def;              // the definition it was built with
  double vstar;                     // dimensionless speed
  int bin_lo;                       // lower neighbouring bin (0..NBIN-2)
  double bin_w;                     // weight of bin_lo + 1 in [0,1] (linear in v*)
  double toe_off;                   // toe-off, fraction of the cycle
  double step_length;               // m
  double cycle_length;              // m, = 2 step_length
  double cycle_duration;            // s, = cycle_length / speed
  double curve_mean[CT_GD_NCURVE];  // rad, cycle mean of each interpolated curve (of its 50
                                    // samples)
  double curve_min[CT_GD_NCURVE];   // rad, cycle minimum (PCHIP is monotone between samples,
                                    // so the smallest sample)
  ctu_pchip curve[CT_GD_NCURVE];    // rad as a function of phase, period 1
} ct_gaitdata;

// Build the coach of a definition from a loaded table: curves, toe-off and step length
// interpolated linearly in v* between the two neighbouring bins, periodic PCHIP per curve.
// CT_ERR_ARG if the table is not loaded, CT_ERR_RANGE from ct_gaitdata_check.
ct_status ct_gaitdata_init(ct_gaitdata* coach, const ct_gaitdata_table* table,
                           const ct_gaitdata_def* def, char* err, int err_sz);

// Pose at time t (s, any real t; t = 0 at a right heel strike). Right-leg phase = t / cycle
// duration mod 1, left = right + 0.5. Angles in radians with the signs of ct_gait_pose:
// hip_flex, knee_flex, ankle_flex (dorsiflexion) from the data with the gains; pelvis_tilt =
// anterior tilt; pelvis_list = -obliquity (> 0 left side up: a rotation about +x);
// pelvis_torsion = -rotation (the encoding's rotz(-torsion): < 0 right side forward);
// trunk_tilt = -pelvis_tilt (upright trunk); pelvis_pos = (speed t, 0, 0) since the data has
// no translations; every other field 0.
void ct_gaitdata_pose(const ct_gaitdata* coach, double t, ct_gait_pose* out);

// Global parameters of a coach.
typedef struct ct_gaitdata_summary_ {
  double speed;          // m/s
  double leg_length;     // m
  double vstar;          // dimensionless speed
  double cycle_duration; // s
  double cycle_length;   // m (stride)
  double step_length;    // m (interpolated between the bins)
  double step_fit;       // m, the study's fit 1.085 v*^0.427 L, for comparison
  double cadence;        // steps per minute, = 120 / cycle_duration
  double toe_off;        // fraction of the cycle
} ct_gaitdata_summary;

// Fill the summary of a coach.
void ct_gaitdata_summarize(const ct_gaitdata* coach, ct_gaitdata_summary* out);

#endif
