// ct_bvhskel_int.h: the parts of the skeleton detection (ct_bvhskel.h) shared by its files:
// the sampled geometry of a clip (ct_bvhskel_geom.c), the chains of sites and segments and the
// name hints (ct_bvhskel_chain.c), the search of legs and arms (ct_bvhskel.c), the warnings
// (ct_bvhskel_warn.c).
#ifndef CT_BVHSKEL_INT_H
#define CT_BVHSKEL_INT_H

#include "ct/motion/ct_bvhskel.h"

#define CT_SK_MAXPT (2 * CT_BVH_MAX_JOINTS)  // points: the joints, then one End Site slot each
#define CT_SK_MAXPATH (CT_BVH_MAX_JOINTS + 1)
#define CT_SK_SAMPLES 240                     // frames sampled for the geometry (all if fewer)

// thresholds of the detection (docs/coach-bvh.md, "Finding the skeleton")
#define CT_SK_SYMMETRY 0.8      // shorter / longer chain of a pair of limbs
#define CT_SK_LEG_MIN 0.15      // a leg's chain, at least this share of the tree's diameter
#define CT_SK_LEG_SCORE 0.3     // the least score of a pair of legs (parallel, away from the body)
#define CT_SK_AMBIGUOUS 0.85    // a second pair scoring this share of the best: ambiguous
#define CT_SK_ARM_MIN 0.4       // an arm's chain, at least this share of a leg's
#define CT_SK_ZERO 0.02         // a piece shorter than this share of its chain: a joint at a site
#define CT_SK_ROLL_DEG 5.0   // two pieces that never bend more than this: one bone (roll, twist),
                             // unless the joint between them is named as another role
#define CT_SK_BEND_DEG 15.0  // ... when some joint of the chain bends by more than this
#define CT_SK_FOREARM 0.5       // the forearm: the last segment of the arm at least this share of
                             // its longest
#define CT_SK_LOW 0.25          // a warning: a second pair of limbs whose tips lie within this
                             // share of a leg above the feet (mean over the frames)
#define CT_SK_SPINE_DEG 45.0    // a warning: the pelvis to the shoulders this far from up

// the clip sampled: world positions of every point at ns frames
typedef struct ct_sk_geom_ {
  const ct_bvh* b;
  int nj, np, ns;            // joints, points (2 nj), samples
  int frame[CT_SK_SAMPLES];     // the sampled frames
  double* pos;               // (ns x np x 3) file units (owned)
  double len[CT_SK_MAXPT];      // each point's bone: the mean distance to its parent joint
  double reach[CT_BVH_MAX_JOINTS];  // the longest chain below each joint
  int deep[CT_BVH_MAX_JOINTS];      // the first point of that chain, -1 for a leaf
  int has_pt[CT_SK_MAXPT];      // 1 when the point exists (End Site slots of joints without one)
  double diameter;           // the longest path between two leaves (file units)
} ct_sk_geom;

// a chain from a junction down to a leaf: its points, grouped into sites (points at one
// place) joined by segments (one bone, pieces of a rolled bone merged)
typedef struct ct_sk_chain_ {
  int n;                     // points on the path
  int node[CT_SK_MAXPATH];      // node[0] the junction
  int nsite;
  int site_first[CT_SK_MAXPATH], site_last[CT_SK_MAXPATH];  // path indices of each site's points
  double seg[CT_SK_MAXPATH];    // segment k joins site k to site k + 1 (nsite - 1 of them)
  double total;              // file units along the path
} ct_sk_chain;

// the detection's state (ct_bvhskel.c, ct_bvhskel_arms.c)
typedef struct ct_sk_det_ {
  ct_sk_geom g;
  ct_bvhskel* sk;
  int named[CT_BVHROLE_N];   // the map's joint of each role, -1
  int J;                     // where the legs branch
  ct_sk_chain leg[2];        // the legs' chains (after the side test: 0 right, 1 left)
  int hip[2];                // each leg's hip site
  double leg_score;
  int K;                     // where the arms branch, -1 none
  ct_sk_chain arm[2];
  int fore[2];               // each arm's forearm segment
} ct_sk_det;

// the arms, once the legs and the up axis are found (ct_bvhskel_arms.c): CT_OK, CT_ERR_MODEL
// (none: no upper body), CT_ERR_CONFIG (the named shoulders are no pair); then their sites
// (0 when no forearm and wrist can be told) and roles
ct_status ct_sk_find_arms(ct_sk_det* d);
int ct_sk_arm_sites(ct_sk_det* d);
void ct_sk_arm_roles(ct_sk_det* d, double share);

// a role's joint and its explanation (printf-style), the name's agreement added
void ct_sk_set_role(ct_sk_det* d, int role, int joint, const char* fmt, ...)
    __attribute__((format(printf, 4, 5)));

// geometry (ct_bvhskel_geom.c)
ct_status ct_sk_geom_init(ct_sk_geom* g, const ct_bvh* b);
void ct_sk_geom_free(ct_sk_geom* g);
const double* ct_sk_pos(const ct_sk_geom* g, int s, int pt);
int ct_sk_parent_pt(const ct_sk_geom* g, int pt);  // the parent joint of a point, -1 for the root
int ct_sk_in_subtree(const ct_sk_geom* g, int pt, int top);  // 1 when pt is top or below it
int ct_sk_nca(const ct_sk_geom* g, int a, int b);  // nearest common ancestor joint of two joints
void ct_sk_world(const ct_bvh* b, int f, double R[][9], double p[][3]);  // frames at frame f

// chains (ct_bvhskel_chain.c)
// the chain from junction through the joint `through` (below it), then down the deepest
// children
void ct_sk_chain_build(const ct_sk_geom* g, int junction, int through, ct_sk_chain* c);
// are the chains below J through a and b mirror images (their longest two consecutive
// segments of similar length)
int ct_sk_mirrored(const ct_sk_geom* g, int J, int a, int b);
int ct_sk_site_joint(const ct_sk_geom* g, const ct_sk_chain* c, int site);  // first joint, -1 none
int ct_sk_site_point(const ct_sk_chain* c, int site);                      // its first point
int ct_sk_before_site(const ct_sk_chain* c, int site);                     // the point before it

// name hints (ct_bvhskel_chain.c): the side a name says (+1 left, -1 right, 0 none), and
// whether it names a role (1) by the common vocabularies
int ct_sk_name_side(const char* name);
int ct_sk_name_role(const char* name, int role);

// once the roles and the leg length are found (ct_bvhskel_warn.c): the warnings of a
// skeleton that looks like no humanoid
void ct_sk_warnings(ct_sk_det* d);

// after the roles (ct_bvhskel_ref.c): the reference-pose frames; the unit and the facing
ct_status ct_bvhskel_ref_frames(ct_bvhskel* sk, const ct_bvh* b);
void ct_bvhskel_finish(ct_bvhskel* sk, const ct_bvh* b);

#endif
