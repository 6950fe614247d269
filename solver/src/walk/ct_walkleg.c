// ct_walkleg.c: one leg of one attempted step of the walking case study (ct_walk.h): the
// candidate points' heights, the driving point, the floor row, and steps 2-4 of a leg (its
// rows, the general solution on its chain, the planted solution and its blend;
// docs/walking.md, docs/contact.md).
#include <math.h>
#include <string.h>

#include "ct_walk_int.h"

// the candidate that drives a leg in this step (ct_walk_driving): the lowest now, or the
// lowest at the step's end under the motion qvel holds (dz on this leg's dofs)
static int driving_point(ct_walk* w, int side) {
  ct_walk_leg* leg = &w->leg[side];
  ct_con row;
  int best = 0;
  double zbest = INFINITY;
  if (w->def.driving == CT_DRIVING_LOWEST) return ct_walk_lowest_point(w, w->trainee_d, side);
  for (int k = 0; k < leg->npts; k++) {
    double x, z;
    ct_walk_floor_row(w, leg, k, 0.0, &row);
    row.measure.fn(row.measure.ctx, w->m, w->trainee_d, &x, w->jrow, w->jscratch);
    z = x;
    for (int v = 0; v < w->m->nv; v++) z += w->jrow[v] * w->qvel[v];
    if (z < zbest) {
      zbest = z;
      best = k;
    }
  }
  return best;
}

// zone thickness a leg uses in its current state and the run's mode
static double leg_thickness(const ct_walk* w, const ct_walk_leg* leg) {
  switch (w->def.mode) {
    case CT_WALK_NONE:
      return 0.0;
    case CT_WALK_SYMMETRIC:
      return w->def.thickness;
    case CT_WALK_DISSYMMETRIC:
      return leg->state == CT_LEG_INVERSE ? w->def.thickness : 0.0;
    default:
      return 0.0;
  }
}

// the floor constraint on one point of a leg
void ct_walk_floor_row(const ct_walk* w, const ct_walk_leg* leg, int point, double thickness,
                      ct_con* row) {
  row->kind = CT_CON_INEQ;
  row->ineq = ctu_default_ineq_def();
  row->ineq.ti = w->def.floor_z;
  row->ineq.thickness = thickness;
  row->ineq.side = 1;
  row->ineq.tol = w->def.tol;
  row->ineq.coach_hold = w->def.strict == CT_STRICT_COACH;
  row->eq = ctu_default_eq_def();
  row->measure = ct_measure_body_point(&leg->pt[point]);
  if (w->def.terrain) {
    // the height above the terrain, z - h(x, y) >= 0: TI is the terrain under the point
    row->ineq.ti = 0;
    row->measure = ct_measure_terrain_height(&leg->tpt[point]);
  }
}


// one chain solve of a leg into v (nv: holds dz on entry), counting its
// numerical warnings
static ct_status leg_solve(ct_walk* w, const mjData* goal, const ct_chain* chain,
                           const ct_con* rows, int nrows, int nsec, const double* f_over,
                           mjtNum* v, ct_correct_diag* cd) {
  ct_status s = ct_correct_chain_priority(&w->cws, &w->def.correct, w->m, goal, w->trainee_d,
                                          chain, rows, nrows, nsec, f_over, v, cd);
  if (s == CT_ERR_NUMERIC) {
    w->diag.numeric_errors++;
    return CT_OK;
  }
  if (s == CT_OK && (cd->pinv.damped > 0 || cd->pinv.rank < 1)) w->diag.singular_steps++;
  return s;
}

// an inequality row x >= ti (side +1) with this zone and tolerance on measure me
static void ineq_row(ct_con* row, double ti, double thickness, double tol, ct_measure me) {
  row->kind = CT_CON_INEQ;
  row->ineq = ctu_default_ineq_def();
  row->ineq.ti = ti;
  row->ineq.thickness = thickness;
  row->ineq.side = 1;
  row->ineq.tol = tol;
  row->eq = ctu_default_eq_def();
  row->measure = me;
}

// the candidates of a leg other than k in contact, at or below the floor +
// CT_WALK_CONTACT_BAND (and, with coach_too, whose coach's are too), the lowest first, at
// most max of them into idx; returns how many
static int contact_candidates(const ct_walk* w, int side, int k, int coach_too, int max,
                              int* idx) {
  const ct_walk_leg* leg = &w->leg[side];
  int used[CT_WALK_MAX_POINTS] = {0}, n = 0;
  const double band = w->def.floor_z + CT_WALK_CONTACT_BAND;
  used[k] = 1;
  while (n < max) {
    int best = -1;
    double zb = band;
    for (int j = 0; j < leg->npts; j++) {
      double z;
      if (used[j] || (coach_too && ct_walk_point_z(w, w->coach_next_d, side, j) > band))
        continue;
      z = ct_walk_point_z(w, w->trainee_d, side, j);
      if (z <= zb) {
        zb = z;
        best = j;
      }
    }
    if (best < 0) break;
    used[best] = 1;
    idx[n++] = best;
  }
  return n;
}

// the other candidates of a planted foot in contact (plant.hold_contacts): those whose coach's
// are in contact too, at most 4 and as many as room allows, each a floor row at f = 1 (goal
// the floor): the foot's corners stay on the ground together while its coach's do, and one is
// let go when its coach's rises
static int contact_holds(ct_walk* w, int side, int k, int room, ct_con* rows, double* f) {
  int idx[4], n = contact_candidates(w, side, k, 1, room < 4 ? room : 4, idx);
  for (int i = 0; i < n; i++) {
    ct_walk_floor_row(w, &w->leg[side], idx[i], 0.0, &rows[i]);
    f[i] = 1.0;
  }
  return n;
}

// the planted solution of a leg into w->qplant (holding dz on entry, as w->qflat): B1, the
// driving point k held (its floor row as the equality height = TI, its x and y at the
// anchor, all at f = 1) with the limit rows; on a flat foot (flat weight fw > 0) also B2, B1
// with the other end of the sole held the same way (foot_base for a point of the rear half,
// else the heel), and qplant = (1 - fw) B1 + fw B2 on the chain (docs/contact.md)
static ct_status planted_solution(ct_walk* w, int side, double h, const mjData* goal,
                                  const ct_chain* chain, const ct_con* rows, int nrows,
                                  int k, ct_walk_step_out* out) {
  ct_walk_leg* leg = &w->leg[side];
  ct_con prow[CT_CORRECT_MAX_ROWS];
  double pf[CT_CORRECT_MAX_ROWS], fw, dzv = 0;
  ct_correct_diag cd;
  ct_status s;
  int np, nb, o, nsec;
  for (int i = 0; i < CT_CORRECT_MAX_ROWS; i++) pf[i] = -1;
  prow[0] = rows[0];
  nb = ct_walk_hold_rows(w, leg, k, h, leg->plant_on, leg->plant_pt, leg->plant_xy, -1, NULL,
                         NULL, &dzv, prow, pf, out->pxy[side]);
  np = nb;
  // (the room left: B2 adds three rows after B1's)
  if (w->plan->def.hold_contacts)
    np += contact_holds(w, side, k, CT_CORRECT_MAX_ROWS - 3 - nb - (nrows - 1), prow + np,
                        pf + np);
  for (int i = 1; i < nrows; i++) prow[np++] = rows[i];
  mju_copy(w->qflat, w->qplant, w->m->nv);
  if ((s = leg_solve(w, goal, chain, prow, np, 0, pf, w->qplant, &cd)) != CT_OK) return s;
  fw = w->plan->def.whole_foot ? ct_plant_flat_weight(w->plan, side, w->t + h) : 0.0;
  out->fw[side] = fw;
  if (!(fw > 0)) return CT_OK;
  o = leg->pt_rear[k] ? CT_POINT_FOOT_BASE : CT_POINT_HEEL;
  out->fpt[side] = o;
  // B2: B1's rows, then the three rows of the other end as the secondary level (the driving
  // point's hold and the limits first: the sole's other end as far as they leave it free)
  ct_walk_floor_row(w, leg, o, 0.0, &prow[np]);
  out->flat[side] = leg->flat;
  {
    const mjtNum* hp = w->coach_next_d->site_xpos + 3 * w->map.site[side][CT_POINT_HEEL];
    const mjtNum* bp = w->coach_next_d->site_xpos + 3 * w->map.site[side][CT_POINT_FOOT_BASE];
    out->flat[side].yaw = atan2(bp[1] - hp[1], bp[0] - hp[0]);
    out->flat[side].dzc = ct_walk_point_z(w, w->coach_next_d, side, o) -
                          ct_walk_point_z(w, w->coach_next_d, side, k);
  }
  nsec = ct_walk_hold_rows(w, leg, o, h, leg->flat_on, leg->flat_pt, leg->flat_xy, k,
                           out->pxy[side], &out->flat[side], &dzv, prow + np, pf + np,
                           out->fxy[side]);
  if ((s = leg_solve(w, goal, chain, prow, np + nsec, nsec, pf, w->qflat, &cd)) != CT_OK)
    return s;
  for (int i = 0; i < chain->ndof; i++) {
    int d = chain->dof[i];
    w->qplant[d] = (1 - fw) * w->qplant[d] + fw * w->qflat[d];
  }
  return CT_OK;
}

// steps 2-4 for one leg: its rows (the floor row of the lowest point, the
// separating test, the joint limits) solved on its chain into w->qvel; a
// planted foot (weight pw > 0) blends that solution with the planted one (the
// plant rows added, at full weight) as (1 - pw) A + pw B, so that a plant
// starts and ends without a jump (docs/contact.md)
ct_status ct_walk_leg_step(ct_walk* w, int side, double h, const mjData* goal, ct_walk_step_out* out) {
  const mjModel* m = w->m;
  ct_walk_leg* leg = &w->leg[side];
  ct_con rows[CT_CORRECT_MAX_ROWS];
  double f_over[CT_CORRECT_MAX_ROWS];
  int k = driving_point(w, side), nrows = 1, need_toe = 0, over = 0, nxy = 0, ncon;
  const ct_chain* chain;
  ct_correct_diag cd;
  ct_status s;
  double pw = w->plan ? ct_plant_weight(w->plan, side, w->t + h) : 0.0;
  out->nclear[side] = 0;
  ct_walk_floor_row(w, leg, k, leg_thickness(w, leg), &rows[0]);
  for (int i = 0; i < CT_CORRECT_MAX_ROWS; i++) f_over[i] = -1;

  // mode separating: the constraint holds (f = 1, goal the floor) when the
  // secondary task's own motion of the point over the step, J dz, would end on
  // or below the floor, and lets go (f = 0) when that motion ends above it
  if (w->def.mode == CT_WALK_SEPARATING) {
    double xt, jdz = 0;
    rows[0].measure.fn(rows[0].measure.ctx, m, w->trainee_d, &xt, w->jrow, w->jscratch);
    for (int v = 0; v < m->nv; v++) jdz += w->jrow[v] * w->qvel[v];
    f_over[0] = xt + jdz < rows[0].ineq.ti + w->def.tol ? 1.0 : 0.0;
  }
  // the other candidates in contact (contacts all), the lowest first
  if (w->def.contacts == CT_CONTACTS_ALL) {
    int idx[CT_WALK_MAX_CONTACTS];
    int n = contact_candidates(w, side, k, 0, CT_WALK_MAX_CONTACTS - nrows, idx);
    for (int i = 0; i < n; i++) {
      ct_walk_floor_row(w, leg, idx[i], leg_thickness(w, leg), &rows[nrows++]);
      if (leg->pt_toes[idx[i]]) need_toe = 1;
    }
  }
  // the swing over the ground ahead (a plan on a terrain): the foot's lowest point, in world
  // height, at or above the ground the coach's foot is going to cross before it lands
  if (w->plan && w->def.terrain && nrows < CT_WALK_MAX_CONTACTS) {
    double c = ct_plant_clearance(w->plan, side, w->t + h), p[3], best[3] = {0, 0, INFINITY};
    int kz = 0;
    for (int j = 0; isfinite(c) && j < leg->npts; j++) {
      ct_body_point_pos(w->trainee_d, &leg->pt[j], p);
      if (p[2] < best[2]) {
        mju_copy3(best, p);
        kz = j;
      }
    }
    if (isfinite(c) &&
        c > ct_terrain_height(w->def.terrain, best[0], best[1], NULL) + CT_WALK_CONTACT_BAND) {
      ineq_row(&rows[nrows++], c, leg_thickness(w, leg), w->def.tol,
               ct_measure_body_point(&leg->pt[kz]));
      if (leg->pt_toes[kz]) need_toe = 1;
      out->nclear[side] = 1;
    }
  }
  // the collision rows (geometry collision): each kept on the ground's tangent plane
  for (int g = 0; g < leg->ngeo; g++) {
    ineq_row(&rows[nrows++], 0.0, 0.0, w->def.tol, ct_measure_body_dir(&leg->geo[g]));
    if (leg->geo[g].pt.body == w->map.toes_body[side]) need_toe = 1;
  }
  out->ngeo[side] = leg->ngeo;
  ncon = nrows;
  // the joint limits join the floor row (the vectorial solution of section 4);
  // a toe row puts the toe dof in the chain (its column is zero in the heel's
  // floor row)
  if (w->def.joint_limits) {
    int toe_lim = 0;
    nrows += ct_walk_limit_rows(w, leg, w->trainee_d, rows + nrows,
                                CT_CORRECT_MAX_ROWS - 5 - ncon, &toe_lim);
    need_toe |= toe_lim;
  }
  out->nlim[side] = nrows - ncon;
  // the follow rows last: the secondary level of the solution (the floor and the limits first)
  if (w->def.contact_xy == CT_CONTACT_XY_FOLLOW)
    nxy = ct_walk_follow_rows(leg, k, rows + nrows, f_over + nrows);
  over = w->def.mode == CT_WALK_SEPARATING || nxy > 0;
  out->active[side] = k;
  out->pw[side] = pw;
  chain = leg->pt_toes[k] || need_toe ? &leg->chain_toe : &leg->chain_ankle;
  if (pw > 0) mju_copy(w->qplant, w->qvel, m->nv);
  if ((s = leg_solve(w, goal, chain, rows, nrows + nxy, nxy, over ? f_over : NULL, w->qvel,
                     &cd)) != CT_OK)
    return s;
  out->tr[side] = cd.tr[0];
  if (over) out->tr[side].f = cd.f[0];  // the automaton reads the f actually used
  out->fw[side] = 0;
  if (!(pw > 0)) return CT_OK;
  if ((s = planted_solution(w, side, h, goal, chain, rows, nrows, k, out)) != CT_OK) return s;
  for (int i = 0; i < chain->ndof; i++) {
    int d = chain->dof[i];
    w->qvel[d] = (1 - pw) * w->qvel[d] + pw * w->qplant[d];
  }
  out->tr[side].f = fmax(out->tr[side].f, pw);
  return CT_OK;
}

