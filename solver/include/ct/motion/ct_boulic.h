// ct_boulic.h: the walking COACH of the case study, the global human walking model of Boulic,
// Magnenat Thalmann and Thalmann (The Visual Computer 6(6):344-358, 1990) as recovered in
// shared/docs/walking-model.md, with its kinematic personification (amplitude and step gains),
// evaluated at any continuous time into a ct_gait_pose. See docs/coach-boulic.md for the
// formulas, the sign conversions, the two errata adopted and the measured properties.
#ifndef CT_BOULIC_H
#define CT_BOULIC_H

#include "ct/motion/ct_gait_pose.h"
#include "ct/math/ct_pchip.h"
#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- the definition
typedef struct ct_boulic_def_ {
  double speed;        // walking speed V, m/s; default 1.4; valid: RV = V / Ht in (0, 3] with
                       // Ht = 0.491 height (the model's range; its published validity for
                       // walking is usually RV <= 2.3, see ct_boulic_summary.beyond_validity)
  double height;       // body height H, m; default 1.75; valid [1, 2.5]
  double hip_gain;     // personification: hip flexion excursion about its cycle mean x this
                       // (both legs); default 1; valid [0, 2] (0 freezes the hip at the mean)
  double knee_gain;    // knee flexion excursion above its cycle minimum (the stance knee) x
                       // this, so the stance knee never hyperextends; default 1; valid [0, 2]
  double ankle_gain;   // ankle dorsiflexion excursion about its cycle mean x this; default 1;
                       // valid [0, 2]
  double step_gain;    // step length x this at the same speed: Lc = step_gain RLc Ht, so the
                       // cycle duration Dc = Lc / V grows by the same factor and support,
                       // swing, double support and RDs follow Dc; default 1; valid [0.5, 2]
                       // with a positive double support 0.252 Dc - 0.143 (else running)
  double hip_blend;    // width in u = (RV - 1.3) / 1.7 of a linear blend from the class b to
                       // the class c hip curve, which removes the model's jump of the hip at
                       // RV = 1.3 (docs/coach-boulic.md, "class joins"); default 0.1; valid
                       // [0, 1]; 0 = the encoding as published (discontinuous at RV = 1.3)
} ct_boulic_def;

// Default definition: 1.4 m/s, 1.75 m, no personification.
ct_boulic_def ct_default_boulic_def(void);

// CT_OK, or CT_ERR_RANGE with a message naming the field into err (for the speed, the valid
// range in m/s at the given height); CT_ERR_ARG for NULL.
ct_status ct_boulic_check(const ct_boulic_def* def, char* err, int err_sz);

// ---------------------------------------------------------------- the coach
typedef enum ct_boulic_class_ {
  CT_BOULIC_CLASS_A = 0,   // RV < 0.5
  CT_BOULIC_CLASS_B,       // 0.5 <= RV < 1.3
  CT_BOULIC_CLASS_C        // 1.3 <= RV <= 3
} ct_boulic_class;

typedef struct ct_boulic_ {
  ct_boulic_def def;       // the definition it was built with
  // global parameters
  double ht;               // m, hip height 0.491 H (thigh + shank)
  double rv;               // relative velocity V / Ht, 1/s
  double rlc;              // relative cycle length 1.346 sqrt(RV) (before step_gain)
  double lc;               // m, cycle length (stride) step_gain RLc Ht
  double dc;               // s, cycle duration Lc / V
  double ds;               // s, support 0.752 Dc - 0.143
  double swing;            // s, swing 0.248 Dc + 0.143
  double dsupport;         // s, each double support 0.252 Dc - 0.143
  double rds;              // relative support Ds / Dc, the right toe-off phase
  double foot_opening;     // rad, 8.5 - 1.4 RV degrees
  ct_boulic_class gclass;  // gait class
  double u;                // class c parameter (RV - 1.3) / 1.7; 0 in classes a and b
  double hip_w;            // weight of the hip curve (1 - hip_w for hip_b): 1 in classes a and
                           // b, min(1, u / hip_blend) in class c (1 if hip_blend = 0)
  // amplitudes of the closed forms (m for translations, deg for angles)
  double av, al, aa;       // vertical, lateral, forward translation amplitudes, m
  double a1, a2, a3, as;   // tilt, list, torsion, shoulder amplitudes, deg
  // control-point curves, rad as functions of the phase (period 1)
  ctu_pchip hip;           // hip flexion of the gait class
  ctu_pchip hip_b;         // class c only: the class b hip flexion, blended in while hip_w < 1
  ctu_pchip knee;          // knee flexion
  ctu_pchip ankle;         // ankle dorsiflexion
  ctu_pchip thorax;        // thorax torsion, the encoding's sign, absolute (not on the pelvis)
  ctu_pchip elbow;         // elbow flexion
  // centres the personification gains scale about, rad (with gain 1 the curves are unchanged)
  double hip_ref;          // cycle mean of the (blended) hip curve
  double knee_ref;         // cycle minimum of the knee curve
  double ankle_ref;        // cycle mean of the ankle curve
} ct_boulic;

// Check the definition and precompute the global parameters and every curve (no allocation;
// ct_boulic_pose then only evaluates). CT_ERR_RANGE from ct_boulic_check.
ct_status ct_boulic_init(ct_boulic* state, const ct_boulic_def* def, char* err, int err_sz);

// Pose at time t (s, finite, t >= 0; t = 0 at a right heel strike): right-leg phase t / Dc mod
// 1, left leg phase + 0.5. pelvis_pos = (V t + forward oscillation, lateral, vertical
// oscillation); angles in radians with the signs of ct_gait_pose.h / ct_walker.h (the
// conversions are listed in docs/coach-boulic.md). CT_ERR_ARG for NULL or a bad t.
ct_status ct_boulic_pose(const ct_boulic* state, double t, ct_gait_pose* out);

// Same at a right-leg phase given in cycles (any finite real; the pose of t = cycles Dc).
ct_status ct_boulic_pose_cycles(const ct_boulic* state, double cycles, ct_gait_pose* out);

// ct_boulic_pose with the signature of ct_pose_fn (ct_walkcoach.h); src is a ct_boulic.
ct_status ct_boulic_pose_fn(const void* src, double t, ct_gait_pose* out);

// Gait events as right-leg phases in [0,1): heel_strike = {0, 0.5}, toe_off = {RDs, RDs -
// 0.5} ([CT_RIGHT], [CT_LEFT]). Multiply by Dc for times within a cycle.
void ct_boulic_events(const ct_boulic* state, double heel_strike[2], double toe_off[2]);

// Global parameters of a coach.
typedef struct ct_boulic_summary_ {
  double speed;            // m/s
  double height;           // m
  double rv;               // relative velocity V / Ht
  double cycle_duration;   // s, Dc
  double cycle_length;     // m, Lc (stride)
  double step_length;      // m, Lc / 2
  double cadence;          // steps per minute, 120 / Dc
  double support;          // s, Ds
  double double_support;   // s, each of the two per cycle
  double rel_support;      // RDs = Ds / Dc, stance fraction of the cycle
  double foot_opening;     // rad
  ct_boulic_class gclass;  // gait class
  char gclass_name;        // 'a', 'b' or 'c'
  double u;                // class c parameter (0 in a, b)
  int beyond_validity;     // 1 if RV > 2.3, the usual published validity limit for walking
} ct_boulic_summary;

// Fill the summary of a coach.
void ct_boulic_summarize(const ct_boulic* state, ct_boulic_summary* out);

#endif
