// ct_judge.h: MuJoCo's judgement of a walking run, frame by frame and across frames
// (docs/dynamics.md, docs/architecture.md "Where a change belongs"): the one home of the
// validation. Per output frame, the contact check of both bodies (ct_walk_validate: geometry
// against the floor or terrain, the four points, leg angles, limits, each leg's transition)
// and their poses kept; at the end of the run, the inverse dynamics of both pose series
// (ct_invdyn), the ground contacts fitted at every frame (ct_grf), the metrics (the frame
// metrics of ct_walkmetrics, the dynamics metrics of ct_dynmetrics) and dynamics.csv.
// Everything is allocated by ct_judge_init; the frame loop allocates nothing.
#ifndef CT_JUDGE_H
#define CT_JUDGE_H

#include <stdint.h>

#include "ct/base/ct_opt.h"
#include "ct/valid/ct_dynmetrics.h"
#include "ct/valid/ct_invdyn.h"
#include "ct/walk/ct_walk.h"

// The config's "dynamics" object.
typedef struct ct_dyn_def_ {
  int enabled;              // 1: judge the run in forces too; default true
  double cutoff_hz;         // Hz, the low-pass before differentiating; default 6 (Winter);
                            // 0: none
  double contact_distance;  // m, a sole corner this close to the ground may carry load;
                            // default 0.01
  double mu;                // friction coefficient of the fitted forces; default 1
  double load_bw;           // BW, a loaded foot / a demand that needs support; default 0.1
  double skate_speed;       // m/s, a loaded foot sliding faster skates under load; default 0.1
} ct_dyn_def;

#define CT_DYN_OPTIONS(X)                                                                     \
  X(enabled, BOOL, "enabled", "true", 0, 0, NULL, "", "judge the run in forces (inverse dynamics)") \
  X(cutoff_hz, NUM, "cutoff_hz", "6", 0, 1000, NULL, "Hz",                                    \
    "zero-lag Butterworth low-pass before differentiating (0: none)")                        \
  X(contact_distance, NUM, "contact_distance", "0.01", 0, 0.2, NULL, "m",                     \
    "a sole corner this close to the ground may carry load")                                 \
  X(mu, NUM, "mu", "1", 0, 5, NULL, "", "friction coefficient of the fitted contact forces")  \
  X(load_bw, NUM, "load_bw", "0.1", 0, 2, NULL, "BW",                                         \
    "a foot carrying this is loaded; a demand this high needs support")                     \
  X(skate_speed, NUM, "skate_speed", "0.1", 0, 5, NULL, "m/s",                                \
    "a loaded foot's points sliding faster skate under load")

extern const ct_opt ct_dyn_options[];
extern const int ct_dyn_noptions;

ct_dyn_def ct_default_dyn_def(void);

typedef struct ct_judge_ {
  ct_dyn_def def;
  const mjModel* m;
  const ct_terrain* terrain;   // NULL: the flat floor
  double margin;               // m, the walker's contact margin
  double height;               // m, the body height (moments in BW H)
  int n;                       // frames
  double dt;                   // s
  ct_walk_frame* frames;       // (n) the validated frames
  ct_invdyn id[2];             // [CT_BODY_*] inverse dynamics (def.enabled)
  ct_grf grf;
  ct_dyn_frame* dyn[2];        // [CT_BODY_*] (n) the forces, after ct_judge_finish
  int nfail[2];                // [CT_BODY_*] frames whose contact fit did not converge
  int body_done[2];            // [CT_BODY_*] 1 once its forces are in dyn
  int done;                    // 1 once both bodies' are
} ct_judge;

// A judge of n frames spaced by dt on model m (the walker's names), the ground terrain (NULL
// or flat: the floor), contact margin and body height of the run. err names the problem.
ct_status ct_judge_init(ct_judge* j, const mjModel* m, const ct_terrain* terrain,
                        const ct_dyn_def* def, double margin, double height, int n, double dt,
                        char* err, int err_sz);

// Frame k at time t of run w (w at that time): validated into j->frames[k], poses kept.
void ct_judge_frame(ct_judge* j, int k, double t, const ct_walk* w);

// The same with coach the data judged as the coach (after ct_kin_forward): the coach as it
// came where the run's coach was moved (root follow: ct_plant_root_base), so that the frame
// metrics' coach_* mean the source's own motion; the forces stay those of w's coach (the
// coach the trainee followed: a clip as it came floats and cannot be judged in forces).
void ct_judge_frame_coach(ct_judge* j, int k, double t, const ct_walk* w, mjData* coach);

// The dynamics of both bodies over the frames (nothing when def.enabled is 0).
ct_status ct_judge_finish(ct_judge* j, char* err, int err_sz);

// The same for one body (CT_BODY_TRAINEE or CT_BODY_COACH).
ct_status ct_judge_finish_body(ct_judge* j, int body, char* err, int err_sz);

// What one body's forces are a function of, hashed: its poses, the frame interval, the
// dynamics options, the model's masses, inertias and geometry, the terrain's elevations. Two
// judges with equal keys compute equal forces (the runs of a sweep share their coach: the
// caller may keep one's and give it to the next, ct_judge_set_body).
uint64_t ct_judge_body_key(const ct_judge* j, int body);

// One body's forces given (n frames, as ct_judge_finish_body would compute them; dyn may be
// j->dyn[body] itself, already filled).
void ct_judge_set_body(ct_judge* j, int body, const ct_dyn_frame* dyn, int nfail);

// The metrics: frames (ct_walk_metrics_compute) and forces (zeros when dynamics are off).
void ct_judge_metrics(const ct_judge* j, const ct_metrics_def* md, ct_walk_metrics* mt,
                      ct_walk_dynamics* dm);

// dynamics.csv at path, atomically: per frame, for the trainee (t_) then the coach (c_), each
// foot's fitted force (x, y, z, N), the residual force and moment (N, N m), the demanded
// centre of pressure and its distance outside the support (m; empty when not read), and the
// hip, knee and ankle torques of each leg (N m). CT_OK without writing when dynamics are off.
ct_status ct_judge_write_csv(const ct_judge* j, const char* path, char* err, int err_sz);

void ct_judge_free(ct_judge* j);

#endif
