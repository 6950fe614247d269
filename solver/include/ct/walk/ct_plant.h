// ct_plant.h: planted feet and the root that follows (beyond the paper; docs/contact.md).
//
// The plan is read off the COACH before the run (the coach is a predefined motion): the coach
// is sampled every `dt` over [0, duration]; per foot, z(t) is the height of the lowest of its
// four points (Fig. 6) and v(t) the horizontal speed of that point (a central difference of
// the same point).
//
// The stance rule (with hysteresis): zmax, vmin, vmax are the extremes of z and v over
// [t - window, t + window], zmin the level_pct percentile of z there (the foot's own stance
// level near t: a clip that floats or sinks has it away from the floor, and a brief dip below
// the stance, at heel strike, does not set it; level_pct = 0 is the minimum); zmax - zmin is
// the step height there. The foot is planted from a
// sample with
//   z - zmin <= height_on + frac_on (zmax - zmin)  and  v - vmin <= speed_on + vfrac_on (vmax - vmin)
// until a sample with
//   z - zmin > height_off + frac_off (zmax - zmin)  or  v - vmin > speed_off + vfrac_off (vmax - vmin).
// Plants shorter than min_stance are dropped, interruptions shorter than min_swing merged.
// (A walking coach's stance foot is not level: the Boulic coach's lowest point rises by 30 mm
// in mid-stance, hence the fraction of the step height rather than a fixed height alone.)
//
// The plant weight of a foot at time t, in [0, 1]: on a plant [a, b],
//   w(t) = s((t - a) / ramp) s((b - t) / ramp),   s(u) = f(1, u) = 3u^2 - 2u^3, u in [0, 1]
// (f the transition function of paper section 3.1 with d = 1; no ramp-in for a plant holding
// t = 0, no ramp-out for one holding the end); 0 outside every plant. The correction
// (ct_walk_attach_plan) blends the paper's solution with the planted one by w, so that a plant
// starts and ends without a jump.
//
// The root offset (root = CT_ROOT_FOLLOW): per planted foot i, the vertical move of the pelvis
// that would put the coach's lowest point of that foot on the ground g under it,
//   o_i(t) = g(x_i, y_i) - z_i(t)                                  (root_ground contact)
//   o_i(t) = (g(x_i, y_i) - floor_z) - max(0, z_i(t) - floor_z)     (root_ground float)
// the coach's lowest point of that foot put on its ground (contact), or only the ground's own
// height change plus the coach's float, never its penetration (float: the legs fold for it). o(t) = min over the planted feet (weight > 0) of o_i: every planted foot can then
// reach its ground by folding. Between plants, o is linear between the neighbouring planted
// samples (held at the ends); then the bound o >= min(0, max over both feet of (g - z)) (the
// pelvis is never lowered by more than the clearance of the lower foot, the swing foot
// included), a centred moving average over `root_smooth` s and a clamp to [-root_max,
// root_max]. The coach's pelvis height is raised by o(t) (ct_plant_root_coach): the trainee
// follows it through dz.
#ifndef CT_PLANT_H
#define CT_PLANT_H

#include "ct/base/ct_opt.h"
#include "ct/kin/ct_coach.h"
#include "ct/walk/ct_walker.h"

#define CT_PLANT_MAX 1024  // plants kept per foot (later ones are ignored, counted)

// CT_ROOT_FIXED ("fixed"): the pelvis is the coach's (the paper)
// CT_ROOT_FOLLOW ("follow"): the coach's pelvis height is raised by the root offset o(t)
#define CT_ROOT_MODE_LIST(X) \
  X(CT_ROOT_FIXED, "fixed") \
  X(CT_ROOT_FOLLOW, "follow")
typedef enum ct_root_mode_ { CT_ROOT_MODE_LIST(CT_ENUM_ID) } ct_root_mode;

// Names as in the config ("fixed", "follow"), NULL-terminated.
extern const char* const ct_root_mode_names[];

// What the root offset puts on the ground under a planted foot.
// CT_ROOT_GROUND_FLOAT ("float"): the coach's float only: a floating foot is lowered onto the
// ground, a sinking one left to the legs (the first release)
// CT_ROOT_GROUND_CONTACT ("contact"): the coach's lowest point, floating or sinking: a sinking
// stance foot is raised onto the ground, so that its lift-off is the coach's rather than a toe
// dragged along the floor
#define CT_ROOT_GROUND_LIST(X) \
  X(CT_ROOT_GROUND_FLOAT, "float") \
  X(CT_ROOT_GROUND_CONTACT, "contact")
typedef enum ct_root_ground_ { CT_ROOT_GROUND_LIST(CT_ENUM_ID) } ct_root_ground;

// Names as in the config ("float", "contact"), NULL-terminated.
extern const char* const ct_root_ground_names[];

// The ground height under (x, y), m; NULL in ct_plant_def: the flat floor at floor_z.
typedef double (*ct_ground_fn)(const void* ctx, double x, double y);

typedef struct ct_plant_def_ {
  int enabled;        // correction.planting: 1 holds planted feet; default 0
  double height_on;   // m above zmin: planted at or below (+ frac_on); default 0.01
  double height_off;  // m above zmin: released above (+ frac_off); default 0.02
  double frac_on;     // fraction of the step height zmax - zmin added to height_on; 0.3
  double frac_off;    // the same for height_off; default 0.4

  double speed_on;      // m/s above vmin: planted at or below (+ vfrac_on); default 0.5
  double speed_off;     // m/s above vmin: released above (+ vfrac_off); default 1.0
  double vfrac_on;      // fraction of the local speed range vmax - vmin added to speed_on; 0
  double vfrac_off;     // the same for speed_off; default 0
  double window;        // s, half-width of the window of the extremes; default 0.75
  double min_stance;    // s, shortest plant kept; default 0.1
  double min_swing;     // s, shorter interruptions are merged; default 0.05
  double level_pct;     // percentile of z over the window taken as the foot's stance level
                        // (the zmin of the rule); 0: the window's minimum (the first release's
                        // rule); default 0
  int whole_foot;       // 1: a flat planted foot is held at both ends of its sole; default 0
  int hold_contacts;    // 1: a planted foot's other candidates in contact, with their coach's,
                        // are kept on the ground too (docs/contact.md); default 0
  double flat_on;       // deg, a planted foot is flat from a sample whose sole (heel to
                        // foot_base) pitches at most this much; default 5
  double flat_off;      // deg, and no longer flat above this; default 10
  double ramp;          // s, entry and exit ramps of the weight (and the clearance's rise);
                        // default 0.1
  int clearance;        // 1: a swing foot clears the ground under the coach's coming path
                        // (ct_plant_clearance; on a terrain); default 0
  double pull_speed;    // m/s, the largest speed at which the planted solution brings the held
                        // point's height onto the floor (a floating foot is pulled down at
                        // most this fast, as dz's gap is saturated); default 0.25
  double dt;            // s, sampling of the coach; default 0.005
  ct_root_mode root;    // default CT_ROOT_FIXED
  ct_root_ground root_ground;   // default CT_ROOT_GROUND_CONTACT
  double root_smooth;   // s, width of the moving average of the root offset; default 0.3
  double root_max;      // m, largest root offset either way; default 0.15
  double floor_z;       // m, the floor (the correction's TI on flat ground; the walk run sets
                        // it from correction.floor); default 0
  ct_ground_fn ground;  // the ground under a point; default NULL (the flat floor)
  const void* ground_ctx;
} ct_plant_def;

// The planting options of the config's "correction" object (ct_opt.h), after the walk's.
#define CT_PLANT_SWITCH_OPTIONS(X)                                                             \
  X(enabled, BOOL, "planting", "false", 0, 0, NULL, "",                                        \
    "planted feet (beyond the paper; docs/contact.md): while the coach's foot is in stance, "  \
    "the driving point is held where the hold started, by rows whose f is the plant weight")  \
  X(root, CHOICE, "root", "fixed", 0, 0, ct_root_mode_names, "",                               \
    "follow: the coach's pelvis height is raised by a smoothed root offset that puts its "     \
    "planted foot on the ground, which the trainee follows (docs/contact.md)")

// The options of "correction.plant": the stance rule and the holds (docs/contact.md).
#define CT_PLANT_OPTIONS(X)                                                                    \
  X(height_on, NUM, "height_on", "0.01", 0, 0.5, NULL, "m",                                    \
    "planted at or below zmin + height_on + frac_on (zmax - zmin) (the coach's lowest point)") \
  X(height_off, NUM, "height_off", "0.02", 0, 0.5, NULL, "m",                                  \
    "released above zmin + height_off + frac_off (zmax - zmin); >= height_on")                \
  X(frac_on, NUM, "frac_on", "0.3", 0, 1, NULL, "", "the step height's share in height_on's rule") \
  X(frac_off, NUM, "frac_off", "0.4", 0, 1, NULL, "",                                          \
    "the step height's share in height_off's rule; >= frac_on")                               \
  X(speed_on, NUM, "speed_on", "0.5", 0, 10, NULL, "m/s",                                      \
    "planted at or below this horizontal speed of the coach's lowest point (+ vfrac_on)")     \
  X(speed_off, NUM, "speed_off", "1", 0, 10, NULL, "m/s", "released above it; >= speed_on")    \
  X(vfrac_on, NUM, "vfrac_on", "0", 0, 1, NULL, "",                                            \
    "the local speed range's share added to speed_on")                                        \
  X(vfrac_off, NUM, "vfrac_off", "0", 0, 1, NULL, "", "the same for speed_off")               \
  X(window, NUM, "window", "0.75", 0.01, 10, NULL, "s", "half-width of the window of zmin, zmax") \
  X(min_stance, NUM, "min_stance", "0.1", 0, 10, NULL, "s", "shorter plants are dropped")     \
  X(min_swing, NUM, "min_swing", "0.05", 0, 10, NULL, "s", "shorter interruptions are merged") \
  X(level_pct, NUM, "level_pct", "0", 0, 100, NULL, "",                                        \
    "the rule's zmin: this percentile of z over the window (0: the minimum)")                 \
  X(whole_foot, BOOL, "whole_foot", "false", 0, 0, NULL, "",                                   \
    "a flat planted foot is also held at the other end of its sole (docs/contact.md)")        \
  X(hold_contacts, BOOL, "hold_contacts", "false", 0, 0, NULL, "",                             \
    "a planted foot's other candidates in contact are kept on the floor too")                 \
  X(flat_on, NUM, "flat_on", "5", 0, 90, NULL, "deg",                                          \
    "a planted foot is flat while its sole pitches at most this much")                        \
  X(flat_off, NUM, "flat_off", "10", 0, 90, NULL, "deg", "and no longer above this; >= flat_on") \
  X(ramp, NUM, "ramp", "0.1", 0, 1, NULL, "s", "the weight's ramps at a plant's start and end") \
  X(clearance, BOOL, "clearance", "false", 0, 0, NULL, "",                                     \
    "on a terrain, a swing foot clears the highest ground under the coach's coming path")     \
  X(pull_speed, NUM, "pull_speed", "0.25", 1e-3, 10, NULL, "m/s",                              \
    "a floating held point is brought down at most this fast; one in the ground at once")     \
  X(root_ground, CHOICE, "root_ground", "contact", 0, 0, ct_root_ground_names, "",             \
    "root follow: the coach's lowest point put on the ground whether it floats or sinks "      \
    "(contact), or only when it floats (float)")                                              \
  X(root_smooth, NUM, "root_smooth", "0.3", 0, 5, NULL, "s",                                   \
    "root follow: the width of the root offset's moving average")                             \
  X(root_max, NUM, "root_max", "0.15", 0, 1, NULL, "m", "root follow: its largest magnitude")

// The tables of the two lists (ct_opt.h).
extern const ct_opt ct_plant_switch_options[];
extern const int ct_plant_switch_noptions;
extern const ct_opt ct_plant_options[];
extern const int ct_plant_noptions;

// Default definition (planting off, root fixed: the defaults of the lists).
ct_plant_def ct_default_plant_def(void);

// CT_OK or CT_ERR_RANGE with a message naming the field (err, err_sz bytes).
ct_status ct_plant_check(const ct_plant_def* def, char* err, int err_sz);

// The plan of a run: plants per foot and the root offset on the sample grid.
typedef struct ct_plant_plan_ {
  ct_plant_def def;
  double duration;                // s, planned span [0, duration]
  int n[2];                       // plants per foot
  int dropped[2];                 // plants beyond CT_PLANT_MAX (ignored)
  double on[2][CT_PLANT_MAX];     // s, plant start (coach's touchdown)
  double off[2][CT_PLANT_MAX];    // s, plant end (coach's lift-off)
  int nsamples;                   // samples of the grid, dt apart from 0
  double* offset;                 // (nsamples) m, the root offset o (0 with root fixed)
  double* clear[2];               // (nsamples) m, per foot the swing clearance (NAN in stance)
  double offset_min, offset_max;  // m, its range
  double planted_fraction[2];     // fraction of [0, duration] with w > 0 per foot
  int nflat[2];                   // flat intervals per foot (within the plants)
  double flat_a[2][CT_PLANT_MAX]; // s, a flat interval's start
  double flat_b[2][CT_PLANT_MAX]; // s, its end
  double flat_fraction[2];        // fraction of [0, duration] flat per foot
} ct_plant_plan;

// Build the plan of coach over [0, duration] (s, > 0) on model m (the walker's names): one
// mjData and the sample buffers are allocated here, before the run (freed by
// ct_plant_plan_free; the plan owns offset). err names what is wrong.
ct_status ct_plant_plan_build(ct_plant_plan* plan, const ct_plant_def* def, const ct_coach* coach,
                              const mjModel* m, double duration, char* err, int err_sz);

// Free a plan (safe on a zeroed or already freed plan).
void ct_plant_plan_free(ct_plant_plan* plan);

// Plant weight of foot side (0 right, 1 left) at time t, in [0, 1].
double ct_plant_weight(const ct_plant_plan* plan, int side, double t);

// Flat weight of foot side at time t, in [0, 1]: the plant weight's ramps on the foot's flat
// intervals (the coach's sole within flat_on..flat_off deg of level while planted), 0
// elsewhere; the correction then also holds the other end of the sole (docs/contact.md).
double ct_plant_flat_weight(const ct_plant_plan* plan, int side, double t);

// The swing clearance of foot side at time t, m (world height), NAN while the foot is planted
// (w > 0) or without def.clearance: the highest ground under the coach's lowest point of the
// foot from t to its next touchdown (the terrain its coming path crosses, the landing
// included), risen from the ground at lift-off over `ramp` s with the transition cubic; on
// flat ground the floor. docs/contact.md, "The swing over a step".
double ct_plant_clearance(const ct_plant_plan* plan, int side, double t);

// Root offset at time t (linear between samples, held beyond the ends), m.
double ct_plant_offset(const ct_plant_plan* plan, double t);

// ---------------------------------------------------------------- the coach with its root
// A coach whose pelvis height is the base coach's raised by the plan's root offset.
typedef struct ct_plant_root_coach_ {
  ct_coach coach;             // the interface (coach.ctx points to this struct)
  const ct_coach* base;       // the coach (caller-owned)
  const ct_plant_plan* plan;  // the offset (caller-owned)
  int root_z;                 // qpos address of the free root's z
} ct_plant_root_coach;

// Wrap base (model m with the walker's names: its free root `root`).
ct_status ct_plant_root_coach_init(ct_plant_root_coach* rc, const ct_coach* base,
                                   const ct_plant_plan* plan, const mjModel* m, char* err,
                                   int err_sz);

// The base coach at t from the moved one (its qpos at t): out's qpos the moved coach's with
// the root offset taken off the root's z, then ct_kin_forward (the coach as it came).
void ct_plant_root_base(const ct_plant_root_coach* rc, const mjModel* m, const mjData* moved,
                        double t, mjData* out);

#endif
