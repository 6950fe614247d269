// ct_blend.h: a walking pose source (ct_pose_fn of ct_walkcoach.h) that blends two periodic
// walking sources A and B (a Boulic coach at its own speed and gains, or the gait-data coach)
// with a weight w(t) going smoothly from 0 to 1 between t0 and t1 (the paper's section 6 and
// Fig. 7: the transition phase between motions of different sources, a "Blending module"
// whose output the correction handles like any other coach). The blend is phase-aligned: a
// common right-leg phase phi(t) advances at the blended cycle frequency, and each source is
// evaluated at its own time phi Dc_X, so both legs of A and B stay in step. Closed forms, no
// table and no allocation: evaluable at any continuous t >= 0. Equations: docs/coach-blend.md.
#ifndef CT_BLEND_H
#define CT_BLEND_H

#include "ct/motion/ct_boulic.h"
#include "ct/motion/ct_gait_pose.h"
#include "ct/motion/ct_gaitdata.h"
#include "ct/base/ct_status.h"

// ---------------------------------------------------------------- the definition
typedef enum ct_blend_kind_ {
  CT_BLEND_BOULIC = 0,    // the Boulic walking model (ct_boulic.h)
  CT_BLEND_GAITDATA = 1   // the normative gait-data coach (ct_gaitdata.h)
} ct_blend_kind;

// Names of the kinds, in ct_blend_kind order, NULL-terminated ("boulic", "gaitdata").
extern const char* const ct_blend_kind_names[];

// One of the two blended sources.
typedef struct ct_blend_source_def_ {
  ct_blend_kind kind;          // default CT_BLEND_BOULIC
  ct_boulic_def boulic;        // kind CT_BLEND_BOULIC: speed (m/s), height, gains
  ct_gaitdata_def gaitdata;    // kind CT_BLEND_GAITDATA: speed (m/s), leg length, gains
} ct_blend_source_def;

typedef struct ct_blend_def_ {
  ct_blend_source_def src[2];  // [0] = A (w = 0), [1] = B (w = 1); default Boulic 1.0 and
                               // 1.8 m/s, no personification
  double t0;                   // s, start of the transition (w = 0 up to t0); default 3; >= 0
  double t1;                   // s, end of the transition (w = 1 from t1 on); default 5; > t0
} ct_blend_def;

// Default definition: Boulic 1.0 m/s -> Boulic 1.8 m/s between 3 and 5 s (1.75 m body).
ct_blend_def ct_default_blend_def(void);

// CT_OK, or CT_ERR_RANGE with a message starting with the field's path relative to the blend
// ("a.speed: ...", "b.knee_gain: ...", "t1: ...") into err; CT_ERR_ARG for NULL.
ct_status ct_blend_check(const ct_blend_def* def, char* err, int err_sz);

// ---------------------------------------------------------------- the source
typedef struct ct_blend_source_ {
  ct_blend_kind kind;
  ct_boulic boulic;            // kind CT_BLEND_BOULIC
  ct_gaitdata gaitdata;        // kind CT_BLEND_GAITDATA
  double speed;                // m/s, V_X (the pose's mean forward speed)
  double cycle;                // s, cycle duration Dc_X
} ct_blend_source;

typedef struct ct_blend_ {
  ct_blend_def def;            // the definition it was built with
  ct_blend_source src[2];      // A, B
} ct_blend;

// Check the definition and build both sources (no allocation; ct_blend_pose then only
// evaluates). table: the loaded gait data, needed only when a source is CT_BLEND_GAITDATA
// (may be NULL otherwise). Errors as ct_blend_check, or from ct_gaitdata_init.
ct_status ct_blend_init(ct_blend* b, const ct_blend_def* def, const ct_gaitdata_table* table,
                        char* err, int err_sz);

// Pose of one source alone at its own time tau (s, >= 0).
ct_status ct_blend_source_pose(const ct_blend_source* s, double tau, ct_gait_pose* out);

// ---------------------------------------------------------------- the blend (pure math)
// Weight w(t) = smoothstep((t - t0) / (t1 - t0)): 0 up to t0, 1 from t1 on, C1 in between.
double ct_blend_weight(double t0, double t1, double t);

// Its integral W(t) = int_0^t w (s), in closed form (the C2 primitive of the smoothstep).
double ct_blend_weight_integral(double t0, double t1, double t);

// ---------------------------------------------------------------- evaluation
// The blend's state at t (s): the weight, the common phase (cycles, phi(0) = 0, increasing)
// and each source's own time tau[X] = phi Dc_X (s; tau[0] = t exactly while t <= t0). Any of
// the outputs may be NULL.
void ct_blend_state(const ct_blend* b, double t, double* w, double* phi, double tau[2]);

// Pose at t (s, finite, t >= 0): every joint angle and the pelvis angles, lateral and vertical
// terms (1 - w) A(tau_A) + w B(tau_B); the pelvis forward position V_A t + (V_B - V_A) W(t) plus
// the blended forward oscillations; phase = phi mod 1. Exactly A's pose at t while t <= t0, and
// exactly B's angles at tau_B from t1 on. CT_ERR_ARG for NULL or a bad t.
ct_status ct_blend_pose(const ct_blend* b, double t, ct_gait_pose* out);

// ct_blend_pose with the signature of ct_pose_fn (ct_walkcoach.h); src is a const ct_blend*.
ct_status ct_blend_pose_fn(const void* src, double t, ct_gait_pose* out);

#endif
