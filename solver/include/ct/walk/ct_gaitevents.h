// ct_gaitevents.h: the gait-event rule of the walking case study, in one place: the stance
// periods of a foot, its touchdowns and lift-offs, and the matching of a trainee's events to
// the coach's (docs/metrics.md). Its constants are the only copy: the metrics use them
// (ct_walkmetrics), and `ct schema` writes them out for the figures.
//
// A foot is a series of heights of its lowest point, z. A stance is a stretch with z at or
// below the contact height h; interruptions shorter than CT_GAIT_MIN_SWING_S are merged into
// it and stances shorter than CT_GAIT_MIN_STANCE_S dropped; a trainee event is matched to the
// coach's nearest within CT_GAIT_MATCH_S. The rule comes in two samplings:
//   - the frame rule, on output frames k dt: spans counted in whole frames (ceil(span / dt)),
//     touchdown = the first frame of a stance, lift-off = the first frame after the stance's
//     lowest frame more than h above its minimum (a coach below the floor lifts off when it
//     starts rising, not when it crosses the floor);
//   - the trace rule, on states at arbitrary increasing times (the step trace) with z linear
//     between two states: touchdown and lift-off are the interpolated crossings of h.
#ifndef CT_GAITEVENTS_H
#define CT_GAITEVENTS_H

// ---------------------------------------------------------------- the rule's constants
#define CT_GAIT_MIN_STANCE_S 0.05      // s, shortest stance kept
#define CT_GAIT_MIN_SWING_S 0.1        // s, shorter interruptions of a stance are merged
#define CT_GAIT_MATCH_S 0.25           // s, a trainee event is matched to the coach's within it
#define CT_GAIT_LAG_THRESHOLD_M 0.001  // m, the trainee lags when above the coach by more
#define CT_GAIT_LAG_SPAN_S 0.3         // s, how far before its touchdown a lag is searched
#define CT_GAIT_MAX_EVENTS 512         // stances kept per foot (later ones are ignored)

// ---------------------------------------------------------------- the frame rule
// Height of a foot's lowest point at output frame k, m.
typedef double (*ct_gait_height_fn)(const void* ctx, int k);

// A foot's heights on n output frames spaced by dt.
typedef struct ct_gait_frames_ {
  ct_gait_height_fn z;   // the height at frame k (0 <= k < n), m
  const void* ctx;       // its state
  int n;                 // frames
  double dt;             // s between two frames
} ct_gait_frames;

// A span of time in whole frames: ceil(span_s / dt).
int ct_gait_span_frames(double span_s, double dt);

// The stance periods [start[i], end[i]) of a foot (frames with z <= h, interruptions shorter
// than CT_GAIT_MIN_SWING_S merged, periods shorter than CT_GAIT_MIN_STANCE_S dropped, both in
// whole frames); start and end hold CT_GAIT_MAX_EVENTS. Returns the number of periods.
int ct_gait_frame_stances(const ct_gait_frames* s, double h, int* start, int* end);

// Lift-off frame of the stance [a, e): the first frame from the period's (last) lowest frame
// on at which z is more than h above the period's minimum; -1 if the period runs to the end
// of the series or z never rises that far.
int ct_gait_frame_liftoff(const ct_gait_frames* s, int a, int e, double h);

// One stance of the frame rule with its events.
typedef struct ct_gait_frame_stance_ {
  int start, end;    // its frames [start, end) (ct_gait_frame_stances)
  int touchdown;     // start, or -1 when the stance holds frame 0 (no touchdown is seen)
  int liftoff;       // ct_gait_frame_liftoff: -1 when none
} ct_gait_frame_stance;

// The stances of a foot with their touchdowns and lift-offs (ct_gait_frame_stances,
// ct_gait_frame_liftoff); out holds CT_GAIT_MAX_EVENTS. Returns the number of stances.
int ct_gait_frame_events(const ct_gait_frames* s, double h, ct_gait_frame_stance* out);

// The event of list (n frames) nearest to frame k within maxd frames, among those >= first
// (the earlier of two equally near); -1 if none. first = 0 for lift-offs (a missing one is
// -1), 1 for touchdowns (a speed at touchdown needs the frame before).
int ct_gait_frame_nearest(const int* list, int n, int k, int maxd, int first);

// Where a trainee starts to lag its coach before its touchdown at frame kt, walking back from
// kt: the earliest frame j such that every frame of [j, kt) has z_trainee - z_coach >
// CT_GAIT_LAG_THRESHOLD_M and (kt - j) dt <= CT_GAIT_LAG_SPAN_S; kt itself when the frame
// before does not lag. dt is the trainee's (both series share the frames).
int ct_gait_frame_lag_start(const ct_gait_frames* trainee, const ct_gait_frames* coach, int kt);

// The first (last = 0) or last (last = 1) frame of [a, e) at which z is lowest.
int ct_gait_frame_lowest(const ct_gait_frames* s, int a, int e, int last);

// ---------------------------------------------------------------- velocity jumps (kinks)
// A kink is a jump of a foot's vertical velocity: the magnetic shoes' hold-then-follow at
// lift-off, a hard stop at touchdown. Measured with no window: the change of the secant speed
// across one frame interval, both neighbouring secants taken whole.

// Secant speed of the interval [j, j + 1]: (z(j + 1) - z(j)) / dt, m/s (0 <= j < n - 1).
double ct_gait_frame_secant(const ct_gait_frames* s, int j);

// The largest upward velocity jump across one interval [k, k + 1], k in [a, b] clamped to
// [1, n - 3]: max of secant(k + 1) - secant(k - 1), m/s (a foot leaving the floor at v, or
// stopped on it from v, gains +v). A kink of z from speed v0 to v1 gives v1 - v0 exactly,
// whatever the sampling and wherever the kink falls in its interval, when z is linear on
// either side over one interval; a curve with continuous velocity gives at most
// 2 dt max|z''|, which vanishes as the frames get finer. *at (may be NULL) gets the k; -1 and
// 0 are returned for an empty range.
double ct_gait_frame_kink(const ct_gait_frames* s, int a, int b, int* at);

// The first frame j in [a, e), j >= 1, at which z crosses the level h upward (dir > 0:
// z(j - 1) <= h < z(j)) or downward (dir < 0: z(j - 1) > h >= z(j)); -1 if none.
int ct_gait_frame_cross(const ct_gait_frames* s, int a, int e, double h, int dir);

// ---------------------------------------------------------------- the trace rule
// A foot's heights on n states at increasing times t[i], z = z[stride i + col] (the step
// trace's layout: stride 4, col body * 2 + side).
typedef struct ct_gait_trace_ {
  const double* t;   // (n) s, increasing
  const double* z;   // (stride n) m
  int stride, col, n;
  int clip;          // 1: heights below the floor (z < 0) read as 0
} ct_gait_trace;

// Height of state i (clipped when s->clip), m.
double ct_gait_trace_z(const ct_gait_trace* s, int i);

// Height at time x, linear between two states and held beyond the ends, m.
double ct_gait_trace_at(const ct_gait_trace* s, double x);

// Time at which the segment from state i - 1 to state i crosses the level h (its midpoint for
// a flat segment, clamped to the segment), s.
double ct_gait_trace_cross(const ct_gait_trace* s, int i, double h);

// One stance of a trace.
typedef struct ct_gait_stance_ {
  double touchdown;  // s, the downward crossing of h; -1 if the stance holds the first state
  double liftoff;    // s, the upward crossing of h; -1 if the stance runs to the last state
  double rise;       // s, its start of rise: the last lowest state before its lift-off
  int touchdown_i;   // its first state at or below h
} ct_gait_stance;

// The stances of a trace (z <= h; interruptions shorter than CT_GAIT_MIN_SWING_S between two
// crossings merged, stances shorter than CT_GAIT_MIN_STANCE_S dropped, the ends of the trace
// standing for a missing crossing); out holds CT_GAIT_MAX_EVENTS. Returns their number.
int ct_gait_trace_stances(const ct_gait_trace* s, double h, ct_gait_stance* out);

enum { CT_GAIT_TOUCHDOWN = 0, CT_GAIT_LIFTOFF = 1 };

// The stance of st (n) whose event (CT_GAIT_TOUCHDOWN or CT_GAIT_LIFTOFF) is nearest to time
// x within CT_GAIT_MATCH_S (the earlier of two equally near; a missing event, -1, never
// matches); -1 if none.
int ct_gait_trace_match(const ct_gait_stance* st, int n, int event, double x);

#endif
