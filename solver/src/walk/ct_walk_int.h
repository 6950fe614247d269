// ct_walk_int.h: private to ct_walk.c and ct_walkrows.c (the walking case study, ct_walk.h):
// a leg's set-up and the rows beside its floor row.
#ifndef CT_WALK_INT_H
#define CT_WALK_INT_H

#include "ct/walk/ct_walk.h"

// One leg's chains, candidate points, joints and ranges, and its starting state.
ct_status ct_walk_leg_init(ct_walk* w, int side, char* err, int err_sz);

// The joint-limit rows of a leg into rows (at most max_rows); *need_toe when the toe joint
// has one.
int ct_walk_limit_rows(const ct_walk* w, const ct_walk_leg* leg, const mjData* d, ct_con* rows,
                       int max_rows, int* need_toe);

// 1 if a leg joint of state d is beyond its range by more than limit_tol.
int ct_walk_limits_violated(const ct_walk* w, const mjData* d);

// The hold rows of a leg's candidate k in a step of h s: rows[0] (its floor row, filled by the
// caller) becomes the equality height = TI (a floating point approached at most plan
// pull_speed x h this step, a point in the ground put on it), rows[1], rows[2] hold its x and
// y at xy (written: held_xy when the hold (held_on, held_pt) is this point's, else where the
// point is now, shifted by the drift of the foot's plant anchor); f[0..2] = 1. Returns the
// rows (3).
// With ref < 0 (the driving point) *dzv is written: the height's change this step. With
// ref >= 0 (the other end of a flat sole: ref the held driving point, ref_xy its anchor,
// *dzv its change) the height's target is ref's target plus the point's height above ref
// when this hold started, changed by as much as the coach's (flat->dzc, the caller's, against
// flat->dzc0), and x, y are ref_xy plus the offset of the two points when this hold started
// (in *flat, with the coach's foot yaw then), turned by the coach's foot yaw since
// (flat->yaw, the caller's): the foot turns and pitches as the coach's does around the held
// point. A new hold (another point, or another ref) takes the offsets of now. Returns the
// rows (3).
int ct_walk_hold_rows(const ct_walk* w, const ct_walk_leg* leg, int k, double h, int held_on,
                      int held_pt, const double held_xy[2], int ref, const double ref_xy[2],
                      ct_walk_flat* flat, double* dzv, ct_con* rows, double* f, double xy[2]);

// The follow rows of a leg's driving point k (ct_contact_xy CT_CONTACT_XY_FOLLOW): its world x
// and y as equalities with f[0..1] = 0, so that the solution moves it horizontally as the
// secondary task does (J_xy dtheta = J_xy dz). Returns the rows written (2).
int ct_walk_follow_rows(const ct_walk_leg* leg, int k, ct_con* rows, double* f);

// What one attempt gives per leg, kept by the acceptance (ct_walk.c).
typedef struct ct_walk_step_out_ {
  int active[2];         // the driving candidate
  ctu_transition tr[2];  // the floor row's transition (f: the f used)
  int nlim[2];           // joint-limit rows
  double pw[2];          // plant weight
  double pxy[2][2];      // the held point's x, y
  double fw[2];          // flat weight
  int fpt[2];            // the other end of the sole held (with fw > 0)
  double fxy[2][2];      // its x, y
  ct_walk_flat flat[2];  // how it is held
  int ngeo[2];           // collision rows
  int nclear[2];         // swing clearance rows
  double hop[2];         // m, the held driving point's height above its goal at the step's end
                         // (0 when the floor row did not hold it from the step's start)
} ct_walk_step_out;

// Height of a candidate point k of a leg in state d (after forward kinematics); on a terrain,
// its height above the ground counted from floor_z.
double ct_walk_point_z(const ct_walk* w, const mjData* d, int side, int k);

// The lowest of the candidate points of a leg in state d.
int ct_walk_lowest_point(const ct_walk* w, const mjData* d, int side);

// The floor constraint on candidate point of a leg, with this zone thickness.
void ct_walk_floor_row(const ct_walk* w, const ct_walk_leg* leg, int point, double thickness,
                       ct_con* row);

// The collision rows' contacts of both legs on the trainee's accepted state (geometry
// collision): mj_collision, then per leg and sole geom the deepest contact with the floor or
// the terrain closer than tol, into leg->geo (leg->ngeo set; 0 without the option).
void ct_walk_collision_points(ct_walk* w);

// The deepest contact of either sole with the floor or the terrain in state d (mj_collision,
// m; +inf when none): the verification of the collision rows.
double ct_walk_sole_depth(const ct_walk* w, mjData* d);

// Steps 2-4 for one leg in a step of h s: its rows solved on its chain into w->qvel (holding
// dz and the other leg's solution on entry), blended with the planted solution while the foot
// is planted; out gets what the acceptance keeps.
ct_status ct_walk_leg_step(ct_walk* w, int side, double h, const mjData* goal,
                           ct_walk_step_out* out);

#endif
