// ct_body.c: a body from the data (ct_body.h): a skeleton's lengths in metres -> the walker's
// segments and stature; the BVH clip as one source of those lengths. docs/walker.md, "The body
// from the clip".
#include "ct/walk/ct_body.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

// ---------------------------------------------------------------- lengths -> walker

// the mean of the sides given (> 0), 0 when neither is
static double sides(const double v[2]) {
  if (v[0] > 0 && v[1] > 0) return 0.5 * (v[0] + v[1]);
  return v[0] > 0 ? v[0] : v[1] > 0 ? v[1] : 0.0;
}

// v if given, else the model's length
static double or_model(double v, double model) { return v > 0 ? v : model; }

// the walker's length of each segment at stature H, for the ratio check (ct_walker_dims's
// lengths of the nominal body)
static void model_segments(double H, ct_walker_segments* m) {
  double L = CT_WALKER_F_FOOT * H;
  m->thigh = CT_WALKER_F_THIGH * H;
  m->shank = CT_WALKER_F_SHANK * H;
  m->heel_back = CT_WALKER_L_HEEL * L;
  m->foot_forward = CT_WALKER_L_FORWARD * L;
  m->toes = CT_WALKER_L_TOES * L;
  m->ankle_height = CT_WALKER_F_ANKLE * H;
  m->hip_half_width = CT_WALKER_F_HIP_HALF * H;
  m->torso = CT_WALKER_F_TORSO * H;
  m->shoulder_half_width = CT_WALKER_F_SHOULDER_HALF * H;
  m->upper_arm = CT_WALKER_F_UPPER_ARM * H;
  m->forearm = CT_WALKER_F_FOREARM * H;
}

ct_status ct_body_walker(const ct_body_lengths* in, ct_walker_def* def, char* err, int err_sz) {
  ct_walker_segments s, m;
  double H, fwd, toes, foot = sides(in->foot);
  if (!in || !def) return CT_ERR_ARG;
  memset(&s, 0, sizeof(s));
  s.thigh = sides(in->thigh);
  s.shank = sides(in->shank);
  if (!(s.thigh > 0 && s.shank > 0)) {
    snprintf(err, (size_t)err_sz, "body: no thigh or no shank length given");
    return CT_ERR_RANGE;
  }
  H = (s.thigh + s.shank) / CT_WALKER_F_LEG;
  if (!(H >= 1.0 && H <= 2.5)) {
    snprintf(err, (size_t)err_sz,
             "body: thigh + shank %.4g m give a stature of %.4g m (leg / %g), outside "
             "walker.height's [1, 2.5] m (a unit guessed wrong? coach.bvh_map, or walker.body "
             "\"model\")", s.thigh + s.shank, H, CT_WALKER_F_LEG);
    return CT_ERR_RANGE;
  }
  model_segments(H, &m);
  fwd = sides(in->foot_forward);
  toes = sides(in->toes);
  if (!(fwd > 0 && toes > 0) && foot > 0) {
    // a foot without a toe joint: split at the model's toe joint
    fwd = foot * CT_WALKER_L_FORWARD / (CT_WALKER_L_FORWARD + CT_WALKER_L_TOES);
    toes = foot - fwd;
  }
  if (fwd > 0 && !(toes > 0)) toes = fwd * CT_WALKER_L_TOES / CT_WALKER_L_FORWARD;  // no tip
  s.foot_forward = or_model(fwd, m.foot_forward);
  s.toes = or_model(toes, m.toes);
  s.heel_back = or_model(sides(in->heel_back), CT_WALKER_L_HEEL /
                                                   (CT_WALKER_L_FORWARD + CT_WALKER_L_TOES) *
                                                   (s.foot_forward + s.toes));
  s.ankle_height = or_model(sides(in->ankle_height),
                            CT_WALKER_F_ANKLE / CT_WALKER_F_LEG * (s.thigh + s.shank));
  s.hip_half_width = or_model(0.5 * in->hip_width, m.hip_half_width);
  s.torso = or_model(in->torso, m.torso);
  s.shoulder_half_width = or_model(0.5 * in->shoulder_width, m.shoulder_half_width);
  s.upper_arm = or_model(sides(in->upper_arm), m.upper_arm);
  s.forearm = or_model(sides(in->forearm), m.forearm);
  // a length far from the model's (a role found at another joint, a helper bone) takes the
  // model's, said in err
  if (err && err_sz > 0) err[0] = '\0';
  for (int i = 0, n = 0; i < CT_WALKER_NSEGMENTS; i++) {
    double* v = &ct_walker_segment_array(&s)[i];
    double mv = ct_walker_segment_carray(&m)[i], r = *v / mv;
    if (!(r >= CT_BODY_RATIO_MIN && r <= CT_BODY_RATIO_MAX && *v <= CT_WALKER_SEGMENT_MAX)) {
      if (err && err_sz > n)
        n += snprintf(err + n, (size_t)(err_sz - n),
                      "%s%s %.4g m is %.3g x the model's at the stature %.4g m, outside [%.3g, "
                      "%g]: the model's %.4g m taken", n ? "; " : "body: ",
                      ct_walker_segment_keys[i], *v, r, H, CT_BODY_RATIO_MIN, CT_BODY_RATIO_MAX, mv);
      if (n >= err_sz) n = err_sz - 1;
      *v = mv;
    }
  }
  def->segments = s;
  def->height = H;
  def->body = CT_WALKER_BODY_CLIP;
  return CT_OK;
}

// ---------------------------------------------------------------- a BVH clip's lengths

// file units: the OFFSET norms summed from joint `top` down to joint `j` (0 when j is top); -1
// when top is not above j
static double chain(const ct_bvh* b, int top, int j) {
  double sum = 0;
  while (j >= 0 && j != top) {
    const double* o = b->joint[j].offset;
    sum += sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    j = b->joint[j].parent;
  }
  return j == top ? sum : -1.0;
}

// file units: the rest position of joint j (its OFFSETs composed from the root, no rotation)
static void rest(const ct_bvh* b, int j, double p[3]) {
  p[0] = p[1] = p[2] = 0;
  for (; j >= 0; j = b->joint[j].parent)
    for (int i = 0; i < 3; i++) p[i] += b->joint[j].offset[i];
}

static double dist(const double a[3], const double c[3]) {
  return sqrt((a[0] - c[0]) * (a[0] - c[0]) + (a[1] - c[1]) * (a[1] - c[1]) +
              (a[2] - c[2]) * (a[2] - c[2]));
}

// metres between two roles' joints along the chain, or an error naming them
static int role_chain(const ct_bvh* b, const ct_bvhskel* sk, int r0, int r1, double metres,
                      double* out, char* err, int err_sz) {
  double u = chain(b, sk->joint[r0], sk->joint[r1]);
  if (u < 0) {
    snprintf(err, (size_t)err_sz, "%s: body: %s '%s' is not below %s '%s'", b->file,
             ct_bvhrole_names[r1], b->joint[sk->joint[r1]].name, ct_bvhrole_names[r0],
             b->joint[sk->joint[r0]].name);
    return 0;
  }
  *out = u * metres;
  return 1;
}

// one side's leg and foot
static int bvh_leg(ct_body_lengths* o, const ct_bvh* b, const ct_bvhskel* sk, int s, double mpu,
                   char* err, int err_sz) {
  int ankle = CT_BVHROLE_LEG(s, CT_BVHLEG_ANKLE), toe = CT_BVHROLE_LEG(s, CT_BVHLEG_TOE);
  const ct_bvhpoint* tp = &sk->tip[s];
  double tip;
  if (!role_chain(b, sk, CT_BVHROLE_LEG(s, CT_BVHLEG_THIGH), CT_BVHROLE_LEG(s, CT_BVHLEG_KNEE),
                  mpu, &o->thigh[s], err, err_sz) ||
      !role_chain(b, sk, CT_BVHROLE_LEG(s, CT_BVHLEG_KNEE), ankle, mpu, &o->shank[s], err,
                  err_sz))
    return 0;
  // the foot's tip: its joint's origin, or that joint's End Site
  if (sk->has_toe[s] && sk->joint[toe] >= 0) {
    if (!role_chain(b, sk, ankle, toe, mpu, &o->foot_forward[s], err, err_sz)) return 0;
    tip = chain(b, sk->joint[toe], tp->joint);
  } else {
    tip = chain(b, sk->joint[ankle], tp->joint);
  }
  if (tip >= 0 && tp->end) tip += sqrt(b->joint[tp->joint].end[0] * b->joint[tp->joint].end[0] +
                                       b->joint[tp->joint].end[1] * b->joint[tp->joint].end[1] +
                                       b->joint[tp->joint].end[2] * b->joint[tp->joint].end[2]);
  if (tip > 0) {
    if (o->foot_forward[s] > 0) o->toes[s] = tip * mpu;
    else o->foot[s] = tip * mpu;
  }
  return 1;
}

ct_status ct_body_from_bvh(ct_body_lengths* o, const ct_bvh* b, const ct_bvhskel* sk, char* err,
                           int err_sz) {
  double mpu, a[3], c[3], hips[3], shoulders[3];
  if (!o || !b || !sk || sk->unit < 0) return CT_ERR_ARG;
  memset(o, 0, sizeof(*o));
  mpu = ct_bvhskel_units[sk->unit].metres;
  for (int s = 0; s < 2; s++)
    if (!bvh_leg(o, b, sk, s, mpu, err, err_sz)) return CT_ERR_MODEL;
  rest(b, sk->joint[CT_BVHROLE_LEG(0, CT_BVHLEG_THIGH)], a);
  rest(b, sk->joint[CT_BVHROLE_LEG(1, CT_BVHLEG_THIGH)], c);
  o->hip_width = dist(a, c) * mpu;
  for (int i = 0; i < 3; i++) hips[i] = 0.5 * (a[i] + c[i]);
  if (!sk->has_upper) return CT_OK;
  for (int s = 0; s < 2; s++)
    if (!role_chain(b, sk, CT_BVHROLE_ARM(s, CT_BVHARM_SHOULDER), CT_BVHROLE_ARM(s, CT_BVHARM_ELBOW),
                    mpu, &o->upper_arm[s], err, err_sz) ||
        !role_chain(b, sk, CT_BVHROLE_ARM(s, CT_BVHARM_ELBOW), CT_BVHROLE_ARM(s, CT_BVHARM_WRIST),
                    mpu, &o->forearm[s], err, err_sz))
      return CT_ERR_MODEL;
  rest(b, sk->joint[CT_BVHROLE_ARM(0, CT_BVHARM_SHOULDER)], a);
  rest(b, sk->joint[CT_BVHROLE_ARM(1, CT_BVHARM_SHOULDER)], c);
  o->shoulder_width = dist(a, c) * mpu;
  for (int i = 0; i < 3; i++) shoulders[i] = 0.5 * (a[i] + c[i]);
  o->torso = dist(hips, shoulders) * mpu;
  return CT_OK;
}
