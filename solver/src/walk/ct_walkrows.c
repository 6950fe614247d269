// ct_walkrows.c: a leg of the walking case study (ct_walk.h): its set-up
// (chains, candidate points and their heights, joints and ranges) and the rows beside its floor
// row: the joint limits and the plant rows of a planted foot (docs/walking.md,
// docs/contact.md).
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct_walk_int.h"

// height of a candidate point of a leg in state d (after forward kinematics); on a terrain,
// its height above the ground counted from floor_z, z - h(x, y) + floor_z, so that every
// comparison with floor_z holds on either ground
double ct_walk_point_z(const ct_walk* w, const mjData* d, int side, int k) {
  double p[3];
  if (w->def.terrain) return ct_terrain_point_gap(&w->leg[side].tpt[k], d) + w->def.floor_z;
  ct_body_point_pos(d, &w->leg[side].pt[k], p);
  return p[2];
}

// the lowest of the candidate points of a leg
int ct_walk_lowest_point(const ct_walk* w, const mjData* d, int side) {
  int best = 0;
  for (int k = 1; k < w->leg[side].npts; k++)
    if (ct_walk_point_z(w, d, side, k) < ct_walk_point_z(w, d, side, best)) best = k;
  return best;
}

// one leg's chains (hip to ankle, hip to toe), candidate points (the four sites
// as points of their bodies, then with CT_POINTS_CORNERS the vertices of the
// two sole boxes), joints and ranges (the rows of joint_limits), and its
// starting state
ct_status ct_walk_leg_init(ct_walk* w, int side, char* err, int err_sz) {
  const mjModel* m = w->m;
  const char* const* names = ct_walker_leg_joint_names[side];
  ct_walk_leg* leg = &w->leg[side];
  ct_status s;
  // chain_ankle: every joint before the toe; chain_toe: all seven
  if ((s = ct_chain_from_joints(&leg->chain_ankle, m, names, CT_LEG_TOE, err, err_sz)) != CT_OK ||
      (s = ct_chain_from_joints(&leg->chain_toe, m, names, CT_LEG_NJOINT, err, err_sz)) != CT_OK)
    return s;
  leg->npts = 0;
  for (int k = 0; k < 4; k++) {
    int site = w->map.site[side][k];
    ct_body_point* bp = &leg->pt[leg->npts];
    bp->body = m->site_bodyid[site];
    bp->axis = 2;
    for (int i = 0; i < 3; i++) bp->pos[i] = m->site_pos[3 * site + i];
    leg->pt_toes[leg->npts++] = bp->body == w->map.toes_body[side];
  }
  if (w->def.points == CT_POINTS_CORNERS) {
    const int geoms[2] = {w->map.foot_geom[side], w->map.toes_geom[side]};
    for (int g = 0; g < 2; g++) {
      int id = geoms[g];
      mjtNum R[9];
      if (m->geom_type[id] != mjGEOM_BOX || m->geom_bodyid[id] < 0) {
        snprintf(err, (size_t)err_sz, "walk: the corner points need box geoms for the feet");
        return CT_ERR_MODEL;
      }
      mju_quat2Mat(R, m->geom_quat + 4 * id);
      for (int c = 0; c < 8; c++) {
        ct_body_point* bp = &leg->pt[leg->npts];
        const mjtNum* hs = m->geom_size + 3 * id;
        double v[3] = {(c & 1 ? 1 : -1) * hs[0], (c & 2 ? 1 : -1) * hs[1],
                       (c & 4 ? 1 : -1) * hs[2]};
        bp->body = m->geom_bodyid[id];
        bp->axis = 2;
        for (int i = 0; i < 3; i++)
          bp->pos[i] =
              m->geom_pos[3 * id + i] + R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
        leg->pt_toes[leg->npts++] = bp->body == w->map.toes_body[side];
      }
    }
  }
  {
    // the rear half of the sole: foot-body points behind the middle of heel and foot_base
    int heel = w->map.site[side][CT_POINT_HEEL], ball = w->map.site[side][CT_POINT_FOOT_BASE];
    double mid = 0.5 * (m->site_pos[3 * heel] + m->site_pos[3 * ball]);
    for (int k = 0; k < leg->npts; k++)
      leg->pt_rear[k] = !leg->pt_toes[k] && leg->pt[k].pos[0] < mid;
  }
  leg->flat_on = 0;
  for (int k = 0; k < leg->npts; k++) {
    leg->tpt[k].terrain = w->def.terrain;
    leg->tpt[k].pt = leg->pt[k];
  }
  for (int k = 0; k < leg->npts; k++)
    for (int a = 0; a < 2; a++) {
      leg->pt_h[k][a] = leg->pt[k];
      leg->pt_h[k][a].axis = a;
    }
  leg->plant_on = 0;
  leg->plant_w = 0;
  for (int j = 0; j < CT_LEG_NJOINT; j++) {
    int id = mj_name2id(m, mjOBJ_JOINT, names[j]);
    int t = m->jnt_type[id];
    leg->jnt[j].joint = id;
    leg->jnt_limited[j] = m->jnt_limited[id] && (t == mjJNT_HINGE || t == mjJNT_SLIDE) &&
                          m->jnt_range[2 * id] < m->jnt_range[2 * id + 1];
    leg->jnt_lo[j] = m->jnt_range[2 * id];
    leg->jnt_hi[j] = m->jnt_range[2 * id + 1];
  }
  leg->nlimit = 0;
  leg->state = CT_LEG_INVERSE;
  leg->active = CT_POINT_HEEL;
  leg->f = 0;
  return CT_OK;
}

// the joint-limit rows of a leg after its floor row: one inequality per limited
// joint whose trainee value q is within limit_zone of a limit or beyond it (x
// >= lo with TD = lo + zone, or x <= hi with TD = hi - zone; the nearer limit
// if both qualify). At most max_rows rows: if more joints qualify, the nearest
// to their limits (smallest signed margin) are kept; with the walker's 7 leg
// joints and CT_CORRECT_MAX_ROWS = 10 (with two plant rows) this never
// truncates. *need_toe is
// set when the toe joint gets a row (the chain must then hold the toe dof).
int ct_walk_limit_rows(const ct_walk* w, const ct_walk_leg* leg, const mjData* d, ct_con* rows,
                       int max_rows, int* need_toe) {
  double margin[CT_LEG_NJOINT];
  int side[CT_LEG_NJOINT], cand[CT_LEG_NJOINT], ncand = 0, n = 0;
  const double zone = w->def.limit_zone;
  *need_toe = 0;
  for (int j = 0; j < CT_LEG_NJOINT; j++) {
    double q, mlo, mhi;
    if (!leg->jnt_limited[j]) continue;
    q = d->qpos[w->m->jnt_qposadr[leg->jnt[j].joint]];
    mlo = q - leg->jnt_lo[j];
    mhi = leg->jnt_hi[j] - q;
    if (mlo >= zone && mhi >= zone) continue;
    side[j] = mlo <= mhi ? 1 : -1;
    margin[j] = fmin(mlo, mhi);
    cand[ncand++] = j;
  }
  // the nearest first (insertion sort of at most 7)
  for (int a = 1; a < ncand; a++)
    for (int b = a; b > 0 && margin[cand[b]] < margin[cand[b - 1]]; b--) {
      int t = cand[b];
      cand[b] = cand[b - 1];
      cand[b - 1] = t;
    }
  for (int a = 0; a < ncand && n < max_rows; a++) {
    int j = cand[a];
    ct_con* row = &rows[n++];
    row->kind = CT_CON_INEQ;
    row->ineq = ctu_default_ineq_def();
    row->ineq.side = side[j];
    row->ineq.ti = side[j] > 0 ? leg->jnt_lo[j] : leg->jnt_hi[j];
    row->ineq.thickness = zone;
    row->ineq.tol = w->def.limit_tol;
    row->eq = ctu_default_eq_def();
    row->measure = ct_measure_joint(&leg->jnt[j]);
    if (j == CT_LEG_TOE) *need_toe = 1;
  }
  return n;
}

// 1 if a leg joint of state d is beyond its range by more than limit_tol
int ct_walk_limits_violated(const ct_walk* w, const mjData* d) {
  for (int side = 0; side < 2; side++) {
    const ct_walk_leg* leg = &w->leg[side];
    for (int j = 0; j < CT_LEG_NJOINT; j++) {
      double q;
      if (!leg->jnt_limited[j]) continue;
      q = d->qpos[w->m->jnt_qposadr[leg->jnt[j].joint]];
      if (!(q >= leg->jnt_lo[j] - w->def.limit_tol && q <= leg->jnt_hi[j] + w->def.limit_tol))
        return 1;
    }
  }
  return 0;
}

// the hold rows of a leg's candidate k (ct_walk_int.h)
int ct_walk_hold_rows(const ct_walk* w, const ct_walk_leg* leg, int k, double h, int held_on,
                      int held_pt, const double held_xy[2], int ref, const double ref_xy[2],
                      ct_walk_flat* flat, double* dzv, ct_con* rows, double* f, double xy[2]) {
  double zt, step = w->plan->def.pull_speed * h;
  // the height's target: the floor, a floating point pulled down at most pull_speed x h in
  // this step; a point in the ground is put on it at once, as the floor row of the unplanted
  // solution does
  rows[0].measure.fn(rows[0].measure.ctx, w->m, w->trainee_d, &zt, NULL, w->jscratch);
  rows[0].kind = CT_CON_EQ;
  rows[0].eq = ctu_default_eq_def();
  if (ref < 0 && leg->ngeo > 0) {
    // the sole touches the ground through a collision row (a step's edge under it): the foot
    // rests there, and the held point only stays above the ground (no pull)
    rows[0].kind = CT_CON_INEQ;
    rows[0].ineq.thickness = 0;
    *dzv = 0;
  } else if (ref < 0) {
    rows[0].eq.target = zt > rows[0].ineq.ti ? fmax(rows[0].ineq.ti, zt - step) : rows[0].ineq.ti;
    *dzv = rows[0].eq.target - zt;
  } else {
    // the other end of the sole: at its height above the driving point's target when this
    // hold started, changed as the coach's (the foot pitches when the coach's does; a sole
    // that is not the lowest part of the foot, toes bent down, stays as it is)
    int side = (int)(leg - w->leg);
    double zr = ct_walk_point_z(w, w->trainee_d, side, ref) - w->def.floor_z + rows[0].ineq.ti;
    if (!(held_on && held_pt == k && flat->ref == ref)) {
      flat->dz0 = zt - zr;
      flat->dzc0 = flat->dzc;
    }
    rows[0].eq.target = zr + *dzv + flat->dz0 + (flat->dzc - flat->dzc0);
  }
  rows[0].eq.tol = w->def.tol;
  f[0] = 1.0;
  if (ref >= 0) {
    // the other end of the sole, around the driving point's anchor: at its offset from the
    // driving point when this hold started, turned by the coach's foot yaw since then (the
    // foot pivots when the coach's does, and is held otherwise); a new hold takes the offset
    // of now (the two anchors fit the foot as it is: no jump)
    double c = cos(flat->yaw - flat->yaw0), sn = sin(flat->yaw - flat->yaw0);
    if (!(held_on && held_pt == k && flat->ref == ref)) {
      double p[3], q[3];
      ct_body_point_pos(w->trainee_d, &leg->pt[k], p);
      ct_body_point_pos(w->trainee_d, &leg->pt[ref], q);
      flat->off[0] = p[0] - q[0];
      flat->off[1] = p[1] - q[1];
      flat->yaw0 = flat->yaw;
      c = 1;
      sn = 0;
    }
    flat->ref = ref;
    xy[0] = ref_xy[0] + c * flat->off[0] - sn * flat->off[1];
    xy[1] = ref_xy[1] + sn * flat->off[0] + c * flat->off[1];
  } else if (held_on && held_pt == k) {
    xy[0] = held_xy[0];
    xy[1] = held_xy[1];
  } else {
    // a new hold: where the point is now; when the foot's plant already held a point, shifted
    // by that point's drift from its anchor, so that the anchor of the foot carries over (no
    // jump: the drift is the last step's residual) and a change of point never lets the foot
    // slide
    double p[3], q[3];
    ct_body_point_pos(w->trainee_d, &leg->pt[k], p);
    xy[0] = p[0];
    xy[1] = p[1];
    if (leg->plant_on) {
      ct_body_point_pos(w->trainee_d, &leg->pt[leg->plant_pt], q);
      xy[0] += leg->plant_xy[0] - q[0];
      xy[1] += leg->plant_xy[1] - q[1];
    }
  }
  for (int a = 0; a < 2; a++) {
    ct_con* row = &rows[1 + a];
    row->kind = CT_CON_EQ;
    row->ineq = ctu_default_ineq_def();
    row->eq = ctu_default_eq_def();
    row->eq.target = xy[a];
    row->eq.tol = w->def.tol;
    row->measure = ct_measure_body_point(&leg->pt_h[k][a]);
    f[1 + a] = 1.0;
  }
  return 3;
}

// the follow rows of a leg's driving point k (ct_walk_int.h)
int ct_walk_follow_rows(const ct_walk_leg* leg, int k, ct_con* rows, double* f) {
  for (int a = 0; a < 2; a++) {
    ct_con* row = &rows[a];
    row->kind = CT_CON_EQ;
    row->ineq = ctu_default_ineq_def();
    row->eq = ctu_default_eq_def();
    row->measure = ct_measure_body_point(&leg->pt_h[k][a]);
    f[a] = 0.0;
  }
  return 2;
}

// 1 if contact c is between a sole geom and the ground (the floor or the terrain)
static int sole_ground(const ct_walk* w, const mjContact* c) {
  int ground = c->geom1 == w->map.floor_geom || c->geom2 == w->map.floor_geom ||
               (w->map.terrain_geom >= 0 &&
                (c->geom1 == w->map.terrain_geom || c->geom2 == w->map.terrain_geom));
  for (int side = 0; ground && side < 2; side++)
    if (c->geom1 == w->map.foot_geom[side] || c->geom2 == w->map.foot_geom[side] ||
        c->geom1 == w->map.toes_geom[side] || c->geom2 == w->map.toes_geom[side])
      return 1;
  return 0;
}

double ct_walk_sole_depth(const ct_walk* w, mjData* d) {
  double deepest = INFINITY;
  mj_collision(w->m, d);
  for (int i = 0; i < d->ncon; i++)
    if (sole_ground(w, &d->contact[i])) deepest = fmin(deepest, d->contact[i].dist);
  return deepest;
}

// the collision rows' contacts (ct_walk_int.h)
void ct_walk_collision_points(ct_walk* w) {
  const mjModel* m = w->m;
  mjData* d = w->trainee_d;
  double best[2][2] = {{INFINITY, INFINITY}, {INFINITY, INFINITY}};
  int at[2][2] = {{-1, -1}, {-1, -1}};
  w->leg[0].ngeo = w->leg[1].ngeo = 0;
  if (w->def.geometry != CT_GEOMETRY_COLLISION) return;
  mj_collision(m, d);
  for (int i = 0; i < d->ncon; i++) {
    const mjContact* c = &d->contact[i];
    if (!sole_ground(w, c) || !(c->dist < w->def.tol)) continue;
    for (int side = 0; side < 2; side++)
      for (int g = 0; g < 2; g++) {
        int geom = g == 0 ? w->map.foot_geom[side] : w->map.toes_geom[side];
        if ((c->geom1 == geom || c->geom2 == geom) && c->dist < best[side][g]) {
          best[side][g] = c->dist;
          at[side][g] = i;
        }
      }
  }
  for (int side = 0; side < 2; side++) {
    ct_walk_leg* leg = &w->leg[side];
    for (int g = 0; g < 2; g++) {
      const mjContact* c;
      ct_body_dir* bd;
      int geom, body;
      double n[3], pf[3], pg[3], rel[3];
      const mjtNum *xb, *R;
      if (at[side][g] < 0) continue;
      c = &d->contact[at[side][g]];
      geom = g == 0 ? w->map.foot_geom[side] : w->map.toes_geom[side];
      // the normal out of the ground into the sole (the frame's first row points from geom1
      // to geom2), the sole's deepest point and the ground's point under it
      for (int a = 0; a < 3; a++) n[a] = c->geom1 == geom ? -c->frame[a] : c->frame[a];
      for (int a = 0; a < 3; a++) {
        pf[a] = c->pos[a] + 0.5 * c->dist * n[a];
        pg[a] = c->pos[a] - 0.5 * c->dist * n[a];
      }
      body = m->geom_bodyid[geom];
      xb = d->xpos + 3 * body;
      R = d->xmat + 9 * body;
      for (int a = 0; a < 3; a++) rel[a] = pf[a] - xb[a];
      bd = &leg->geo[leg->ngeo++];
      bd->pt.body = body;
      bd->pt.axis = 2;
      for (int a = 0; a < 3; a++)
        bd->pt.pos[a] = R[a] * rel[0] + R[3 + a] * rel[1] + R[6 + a] * rel[2];
      for (int a = 0; a < 3; a++) bd->n[a] = n[a];
      bd->off = -(n[0] * pg[0] + n[1] * pg[1] + n[2] * pg[2]);
    }
  }
}
