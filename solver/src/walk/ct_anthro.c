// ct_anthro.c: the walker's inertials from de Leva 1996's table (ct_anthro.h, docs/walker.md).
#include "ct/walk/ct_anthro.h"

#include <string.h>

#define ROW_(id, name, m, c, rs, rt, rl, a, b) {name, m, c, {rs, rt, rl}, a, b},
const ct_anthro_row ct_anthro_table[CT_SEG_COUNT] = {CT_ANTHRO_SEGMENT_LIST(ROW_)};
#undef ROW_
#define NAME_(id, name) name,
const char* const ct_anthro_body_names[CT_AB_COUNT] = {CT_ANTHRO_BODY_LIST(NAME_)};
#undef NAME_

// de Leva's lower trunk (omphalion to the mid-hip point), % of the body mass: the share of the
// trunk that the pelvis body carries (the rest, upper and middle trunk, is the torso's)
#define LOWER_TRUNK_PCT 11.17

// a segment of the table on the walker: length L, centre of mass at `from + com_pct % (to -
// from)`, principal moments about its centre with the longitudinal radius on axis `axis`
// (2: z for the trunk, the head and the limbs; 0: x for the foot)
static ct_anthro_body segment(int seg, double mass, double L, const double from[3],
                              const double to[3], int axis) {
  const ct_anthro_row* r = &ct_anthro_table[seg];
  ct_anthro_body b;
  double c = r->com_pct / 100.0;
  b.mass = mass * r->mass_pct / 100.0;
  for (int i = 0; i < 3; i++) b.com[i] = from[i] + c * (to[i] - from[i]);
  // radii: sagittal about x, transverse about y, longitudinal about z; the foot's long axis
  // is x, so its longitudinal radius goes to x and its sagittal one to z
  {
    double rs = r->r_pct[0] / 100.0 * L, rt = r->r_pct[1] / 100.0 * L,
           rl = r->r_pct[2] / 100.0 * L;
    b.inertia[0] = b.mass * (axis == 0 ? rl * rl : rs * rs);
    b.inertia[1] = b.mass * rt * rt;
    b.inertia[2] = b.mass * (axis == 0 ? rs * rs : rl * rl);
  }
  return b;
}

// the moments of a body about a point offset by o from its centre (parallel axes, diagonal)
static void shifted(const ct_anthro_body* b, const double o[3], double I[3]) {
  I[0] = b->inertia[0] + b->mass * (o[1] * o[1] + o[2] * o[2]);
  I[1] = b->inertia[1] + b->mass * (o[0] * o[0] + o[2] * o[2]);
  I[2] = b->inertia[2] + b->mass * (o[0] * o[0] + o[1] * o[1]);
}

// two bodies in one frame as one: mass, centre, moments about the centre
static ct_anthro_body combine(const ct_anthro_body* a, const ct_anthro_body* b) {
  ct_anthro_body s;
  double Ia[3], Ib[3], oa[3], ob[3];
  s.mass = a->mass + b->mass;
  for (int i = 0; i < 3; i++) s.com[i] = (a->mass * a->com[i] + b->mass * b->com[i]) / s.mass;
  for (int i = 0; i < 3; i++) {
    oa[i] = a->com[i] - s.com[i];
    ob[i] = b->com[i] - s.com[i];
  }
  shifted(a, oa, Ia);
  shifted(b, ob, Ib);
  for (int i = 0; i < 3; i++) s.inertia[i] = Ia[i] + Ib[i];
  return s;
}

// a segment split in two bodies: the second takes mass m2 at centre c2, the first the rest,
// placed so that the pair's centre is the segment's; the segment's moments about its centre,
// less the parallel-axis terms of the two centres, are shared in proportion to the masses
static void split(const ct_anthro_body* seg, double m2, const double c2[3], ct_anthro_body* b1,
                  ct_anthro_body* b2) {
  double m1 = seg->mass - m2, o1[3], o2[3];
  b1->mass = m1;
  b2->mass = m2;
  for (int i = 0; i < 3; i++) {
    b2->com[i] = c2[i];
    b1->com[i] = (seg->mass * seg->com[i] - m2 * c2[i]) / m1;
    o1[i] = b1->com[i] - seg->com[i];
    o2[i] = c2[i] - seg->com[i];
  }
  {
    double pa[3] = {m1 * (o1[1] * o1[1] + o1[2] * o1[2]) + m2 * (o2[1] * o2[1] + o2[2] * o2[2]),
                    m1 * (o1[0] * o1[0] + o1[2] * o1[2]) + m2 * (o2[0] * o2[0] + o2[2] * o2[2]),
                    m1 * (o1[0] * o1[0] + o1[1] * o1[1]) + m2 * (o2[0] * o2[0] + o2[1] * o2[1])};
    for (int i = 0; i < 3; i++) {
      double rest = seg->inertia[i] - pa[i];
      // (never below zero on the walker's proportions; kept positive for any caricature)
      if (rest < 1e-3 * seg->inertia[i]) rest = 1e-3 * seg->inertia[i];
      b1->inertia[i] = rest * m1 / seg->mass;
      b2->inertia[i] = rest * m2 / seg->mass;
    }
  }
}

static void moved(ct_anthro_body* b, double dx, double dy, double dz) {
  b->com[0] -= dx;
  b->com[1] -= dy;
  b->com[2] -= dz;
}

// one leg's four bodies, each in its own frame (ct_walker.c's wr_leg)
static void leg(const ct_walker_dims* d, double mass, ct_anthro_body* out) {
  const double hip[3] = {0, 0, 0}, knee[3] = {0, 0, -d->thigh};
  const double knee0[3] = {0, 0, 0}, ankle[3] = {0, 0, -d->shank};
  double ah = d->ankle_height, th = d->toe_height;
  // the foot's table line runs heel to toe tip; its centre is put at half the ankle height
  // above the sole (the line lies on the sole, the mass does not)
  const double heel[3] = {-d->heel_back, 0, -0.5 * ah};
  const double tip[3] = {d->foot_forward + d->toes, 0, -0.5 * ah};
  ct_anthro_body foot = segment(CT_SEG_FOOT, mass, d->foot, heel, tip, 0);
  double vf = (d->foot_forward + d->heel_back) * ah, vt = d->toes * 2.0 * th;
  const double toes_c[3] = {d->foot_forward + 0.5 * d->toes, 0, -ah + th};
  out[0] = segment(CT_SEG_THIGH, mass, d->thigh, hip, knee, 2);
  out[1] = segment(CT_SEG_SHANK, mass, d->shank, knee0, ankle, 2);
  split(&foot, foot.mass * vt / (vf + vt), toes_c, &out[2], &out[3]);
  moved(&out[3], d->foot_forward, 0, -ah + th);   // into the toes' frame, at the toe joint
}

// one arm's two bodies (ct_walker.c's wr_arm)
static void arm(const ct_walker_dims* d, double mass, ct_anthro_body* out) {
  double ua = d->upper_arm, fa = d->forearm, ha = d->hand;
  const double sh[3] = {0, 0, 0}, el[3] = {0, 0, -ua};
  const double el0[3] = {0, 0, 0}, wr[3] = {0, 0, -fa}, met[3] = {0, 0, -fa - ha};
  ct_anthro_body forearm = segment(CT_SEG_FOREARM, mass, fa, el0, wr, 2);
  ct_anthro_body hand = segment(CT_SEG_HAND, mass, ha, wr, met, 2);
  out[0] = segment(CT_SEG_UPPER_ARM, mass, ua, sh, el, 2);
  out[1] = combine(&forearm, &hand);
}

void ct_anthro_walker(const ct_walker_dims* d, double H, double mass,
                      ct_anthro_body out[CT_AB_COUNT]) {
  double trunk_L = d->torso, lumbar = d->lumbar;
  double head_L = (CT_WALKER_F_NECK + CT_WALKER_F_HEAD) * H;
  // the trunk: C7 (the shoulder line) to the mid-hip point, in the pelvis frame
  const double c7[3] = {0, 0, trunk_L}, midhip[3] = {0, 0, 0};
  const double pelvis_c[3] = {0, 0, 0.5 * lumbar};   // the pelvis capsule's centre
  const double vertex[3] = {0, 0, head_L}, c7h[3] = {0, 0, 0};
  ct_anthro_body trunk = segment(CT_SEG_TRUNK, mass, trunk_L, c7, midhip, 2);
  memset(out, 0, sizeof(ct_anthro_body) * CT_AB_COUNT);
  split(&trunk, mass * LOWER_TRUNK_PCT / 100.0, pelvis_c, &out[CT_AB_TORSO], &out[CT_AB_PELVIS]);
  moved(&out[CT_AB_TORSO], 0, 0, lumbar);   // into the torso's frame, at the lumbar joint
  out[CT_AB_HEAD] = segment(CT_SEG_HEAD, mass, head_L, vertex, c7h, 2);
  arm(d, mass, &out[CT_AB_R_UPPER_ARM]);
  arm(d, mass, &out[CT_AB_L_UPPER_ARM]);
  leg(d, mass, &out[CT_AB_R_THIGH]);
  leg(d, mass, &out[CT_AB_L_THIGH]);
}
