// ct_walker.h: the full-body walker of the walking case study, generated as MJCF with the
// proportions of shared/docs/walking-model.md and optional caricatures, and the mapping of a
// ct_gait_pose onto its qpos. Any MJCF used as a walker must provide the names below.
//
// Names (prefix "r_" right, "l_" left):
//   joints  root (free, pelvis), lumbar_tilt, thorax_torsion,
//           {r,l}_hip_flex, _hip_abd, _hip_rot, _knee, _ankle_flex, _ankle_inv, _toe,
//           {r,l}_shoulder_flex, _elbow
//   sites   {r,l}_heel, _foot_base (on the foot, moved by the ankle),
//           {r,l}_toe_base, _toe_tip (on the toes, moved by the toe joint)
//   geoms   floor (plane at z = 0), {r,l}_foot, {r,l}_toes (the only geoms that collide,
//           and only with the floor; their margin = gap reports near contacts for Float)
//   bodies  pelvis, {r,l}_thigh, _shank, _foot, _toes
#ifndef CT_WALKER_H
#define CT_WALKER_H

#include "ct/base/ct_opt.h"
#include <mujoco/mujoco.h>
#include "ct/motion/ct_gait_pose.h"
#include "ct/base/ct_status.h"
#include "ct/walk/ct_terrain.h"

// ---------------------------------------------------------------- body proportions
// The one table of the walker's proportions: fractions of the body height H
// (shared/docs/walking-model.md, after Drillis and Contini). The foot's own fractions, the
// radii and the joint ranges are details of the generated MJCF (ct_walker.c).
#define CT_WALKER_F_THIGH 0.245          // hip joint to knee joint
#define CT_WALKER_F_SHANK 0.246          // knee joint to ankle joint
#define CT_WALKER_F_LEG (CT_WALKER_F_THIGH + CT_WALKER_F_SHANK)
                                         // thigh + shank = the hip height Ht of the walking
                                         // model, 0.491 H (the sum is 0.491 exactly in double)
#define CT_WALKER_F_FOOT 0.143           // heel to toe tip
#define CT_WALKER_F_HIP_HALF 0.0955      // half distance between the hip joints
#define CT_WALKER_F_ANKLE 0.039          // ankle joint above the sole
#define CT_WALKER_F_TORSO 0.288          // hip joints to shoulder joints
#define CT_WALKER_F_LUMBAR 0.05          // lumbar joint above the hip joints (a choice, ~L5/S1)
#define CT_WALKER_F_NECK 0.052           // shoulder joints to the chin
#define CT_WALKER_F_HEAD 0.130           // chin to the top of the head
#define CT_WALKER_F_SHOULDER_HALF 0.1295 // half distance between the shoulder joints
#define CT_WALKER_F_UPPER_ARM 0.188
#define CT_WALKER_F_FOREARM 0.152
#define CT_WALKER_F_HAND 0.108
// the foot, as fractions of its length L (heel to toe tip): heel | ankle | toe joint | tip
#define CT_WALKER_L_HEEL 0.20            // heel behind the ankle
#define CT_WALKER_L_FORWARD 0.53         // toe joint (metatarsal heads) ahead of the ankle
#define CT_WALKER_L_TOES 0.27            // toe joint to toe tip

// ---------------------------------------------------------------- the leg joints
// The seven joints of a leg, hip to toe: (index, name without the side prefix "r_" / "l_").
// The one list of them: the chains and joint-limit rows of ct_walk, the leg angles of a
// validated frame (ct_walkmetrics), the trajectory columns (ct_walkexp) come from it.
#define CT_LEG_JOINT_LIST(X)              \
  X(CT_LEG_HIP_FLEX, "hip_flex")          \
  X(CT_LEG_HIP_ABD, "hip_abd")            \
  X(CT_LEG_HIP_ROT, "hip_rot")            \
  X(CT_LEG_KNEE, "knee")                  \
  X(CT_LEG_ANKLE_FLEX, "ankle_flex")      \
  X(CT_LEG_ANKLE_INV, "ankle_inv")        \
  X(CT_LEG_TOE, "toe")

typedef enum ct_leg_joint_ {
#define CT_LEG_JOINT_ENUM_(id, name) id,
  CT_LEG_JOINT_LIST(CT_LEG_JOINT_ENUM_)
#undef CT_LEG_JOINT_ENUM_
  CT_LEG_NJOINT                  // 7
} ct_leg_joint;

// The leg joints' names without the side prefix ("hip_flex", ..., "toe").
extern const char* const ct_walker_leg_joint_short[CT_LEG_NJOINT];

// The leg joints' model names by side, [0] right ("r_hip_flex", ...), [1] left.
extern const char* const ct_walker_leg_joint_names[2][CT_LEG_NJOINT];

// ---------------------------------------------------------------- definition
// Where the walker's segments come from (walker.body): "model", the fractions of the height
// above; "clip", a BVH coach's own bone lengths (set by the experiment from the clip through
// ct_body.h: docs/walker.md, "The body from the clip").
#define CT_WALKER_BODY_LIST(X) X(CT_WALKER_BODY_MODEL, "model") X(CT_WALKER_BODY_CLIP, "clip")
typedef enum ct_walker_body_ { CT_WALKER_BODY_LIST(CT_ENUM_ID) } ct_walker_body;
extern const char* const ct_walker_body_names[];

// Explicit segment lengths, m, before the caricatures. Each 0 (the default): the model's
// fraction of the height (CT_WALKER_F_*; the foot's heel from the foot's own fractions).
// A definition whose segments are all 0 gives the walker of the fractions byte for byte.
#define CT_WALKER_SEGMENT_LIST(X)                                                             \
  X(thigh, "thigh", "hip joint to knee joint")                                                \
  X(shank, "shank", "knee joint to ankle joint")                                              \
  X(heel_back, "heel_back", "heel behind the ankle joint")                                    \
  X(foot_forward, "foot_forward", "ankle joint to the toe joint")                             \
  X(toes, "toes", "toe joint to the toe tip")                                                 \
  X(ankle_height, "ankle_height", "ankle joint above the sole")                               \
  X(hip_half_width, "hip_half_width", "half the distance between the hip joints")             \
  X(torso, "torso", "hip joints' midpoint to the shoulder joints' midpoint")                  \
  X(shoulder_half_width, "shoulder_half_width", "half the distance between the shoulder joints") \
  X(upper_arm, "upper_arm", "shoulder joint to elbow joint")                                  \
  X(forearm, "forearm", "elbow joint to wrist joint")
typedef struct ct_walker_segments_ {
#define CT_WALKER_SEGMENT_MEMBER_(m, key, doc) double m;
  CT_WALKER_SEGMENT_LIST(CT_WALKER_SEGMENT_MEMBER_)
#undef CT_WALKER_SEGMENT_MEMBER_
} ct_walker_segments;
#define CT_WALKER_NSEGMENTS 11
#define CT_WALKER_SEGMENT_MAX 2.0   // m, the longest segment ct_walker_check accepts

// The segments as an array in the list's order (a view of the struct), and their keys.
extern const char* const ct_walker_segment_keys[CT_WALKER_NSEGMENTS];
double* ct_walker_segment_array(ct_walker_segments* s);
const double* ct_walker_segment_carray(const ct_walker_segments* s);

// 1 when any segment is given (nonzero).
int ct_walker_segments_given(const ct_walker_segments* s);

typedef struct ct_walker_def_ {
  double height;        // body height H, m; default 1.75; valid [1.0, 2.5]
  double leg_scale;     // caricature: thigh and shank lengths x this; default 1; valid [0.5, 2]
  double thigh_shank;   // caricature: thigh/shank length ratio (their sum kept); default
                        // 0.245/0.246 (nominal); valid [0.5, 2]
  double foot_scale;    // caricature: foot and toe lengths x this; default 1; valid [0.5, 2]
  double margin;        // contact margin = gap of the foot geoms, m; default 0.05; valid [0, 0.5]
  double mass;          // body mass, kg, shared by the segments as de Leva 1996's fractions
                        // (ct_anthro.h); default 70; valid [20, 200]
  ct_walker_body body;  // where the segments come from; default model (a BVH coach: clip,
                        // set by the experiment)
  ct_walker_segments segments;  // explicit lengths; default all 0 (the fractions of height);
                                // the caricatures apply on top of them
} ct_walker_def;

// The options of the config's "walker" object (ct_opt.h). thigh_shank's default is the nominal
// body's ratio, CT_WALKER_F_THIGH / CT_WALKER_F_SHANK.
#define CT_WALKER_OPTIONS(X)                                                                   \
  X(height, NUM, "height", "1.75", 1, 2.5, NULL, "m", "body height H")                        \
  X(leg_scale, NUM, "leg_scale", "1", 0.5, 2, NULL, "", "caricature: thigh and shank lengths x this") \
  X(thigh_shank, NUM, "thigh_shank", NULL, 0.5, 2, NULL, "",                                   \
    "caricature: thigh / shank ratio (their sum kept)")                                       \
  X(foot_scale, NUM, "foot_scale", "1", 0.5, 2, NULL, "", "caricature: foot length x this")   \
  X(margin, NUM, "margin", "0.05", 0, 0.5, NULL, "m",                                          \
    "contact margin (= gap) of the foot geoms, caps Float")                                   \
  X(mass, NUM, "mass", "70", 20, 200, NULL, "kg",                                             \
    "body mass, shared by the segments as de Leva 1996's fractions")                          \
  X(body, CHOICE, "body", NULL, 0, 0, ct_walker_body_names, "",                                \
    "the segments: \"model\" (fractions of height) or \"clip\" (the BVH coach's bone lengths; " \
    "the default for coach.source \"bvh\", height then the clip's stature)")

extern const ct_opt ct_walker_options[];
extern const int ct_walker_noptions;

// Default definition: the nominal 1.75 m body.
ct_walker_def ct_default_walker_def(void);

// The same body without its caricatures: def's height, margin, body and segments, every other
// member the default's (the nominal body a coach is calibrated on).
ct_walker_def ct_walker_nominal_def(const ct_walker_def* def);

// CT_OK or CT_ERR_RANGE with a message naming the field into err.
ct_status ct_walker_check(const ct_walker_def* def, char* err, int err_sz);

// Segment lengths of a definition, m (caricatures applied).
typedef struct ct_walker_dims_ {
  double thigh, shank, foot, toes;     // thigh: hip to knee joint, shank: knee to ankle joint,
                                       // foot: heel to toe tip (= heel_back + foot_forward +
                                       // toes), toes: from toe joint to toe tip
  double hip_half_width;               // half distance between the hip joints
  double ankle_height;                 // ankle joint above the sole when standing flat
  double heel_back;                    // heel behind the ankle
  double foot_forward;                 // toe joint (metatarsal heads) ahead of the ankle
  double standing_pelvis_z;            // pelvis (hip joints) height standing straight, feet flat
                                       // (= thigh + shank + ankle_height)
  // added by the walker module
  double leg;                          // thigh + shank (the coach's Ht = CT_WALKER_F_LEG H when
                                       // nominal)
  double foot_width;                   // width of the foot and toe boxes
  double toe_height;                   // toe joint above the sole (= half the toe box height)
  double toe_base_forward;             // toe_base site ahead of the toe joint
  // the upper body (no caricature applies to it)
  double torso;                        // hip joints to the shoulder joints
  double lumbar;                       // lumbar joint above the hip joints
  double shoulder_z;                   // shoulder joints above the lumbar joint
  double shoulder_half_width;          // half distance between the shoulder joints
  double upper_arm, forearm, hand;     // shoulder to elbow, elbow to wrist, wrist to knuckles
} ct_walker_dims;

// Dimensions of a definition.
void ct_walker_dimensions(const ct_walker_def* def, ct_walker_dims* dims);

// Write the MJCF of a definition into buf (NUL-terminated). Returns its length, or -1 if
// buf_sz is too small (or def fails ct_walker_check). Numbers are printed with "%.10g" in the
// C locale, so the text is a pure function of def.
int ct_walker_mjcf(const ct_walker_def* def, char* buf, int buf_sz);

// The MJCF of a definition on a terrain (ct_terrain.h): the heightfield's asset, geom, pairs
// and contact room added; NULL or a flat terrain gives ct_walker_mjcf's text byte for byte.
int ct_walker_mjcf_terrain(const ct_walker_def* def, const ct_terrain* terrain, char* buf,
                           int buf_sz);

// A buffer size that always holds ct_walker_mjcf's text, bytes.
#define CT_WALKER_MJCF_MAX 65536

// Write the MJCF of a definition to a file (mujoco_models/walker.xml is the default one).
// CT_ERR_RANGE (bad def) or CT_ERR_IO with a message naming the path into err.
ct_status ct_walker_write_mjcf(const ct_walker_def* def, const char* path, char* err,
                               int err_sz);

// Generate and compile the walker of a definition. NULL with a message in err on failure.
mjModel* ct_walker_load(const ct_walker_def* def, char* err, int err_sz);

// The same on a terrain, its elevations copied into the model (ct_terrain_apply); NULL or a
// flat terrain gives ct_walker_load's model.
mjModel* ct_walker_load_terrain(const ct_walker_def* def, const ct_terrain* terrain, char* err,
                                int err_sz);

// ---------------------------------------------------------------- the model's layout
typedef struct ct_walker_map_ {
  int root_qadr;                 // qpos address of the free root (7 values)
  int lumbar_qadr, thorax_qadr;  // lumbar_tilt, thorax_torsion; -1 if the model lacks them
  int hip_flex_qadr[2], hip_abd_qadr[2], hip_rot_qadr[2], knee_qadr[2];
  int ankle_flex_qadr[2], ankle_inv_qadr[2], toe_qadr[2];
  int leg_qadr[2][CT_LEG_NJOINT];  // [side][ct_leg_joint] the same seven, in the list's order
  int shoulder_qadr[2], elbow_qadr[2];           // -1 if absent
  int site[2][4];                // [side][CT_POINT_*] site ids
  int foot_geom[2], toes_geom[2], floor_geom;
  int terrain_geom;              // the heightfield geom "terrain" (ct_terrain.h); -1: none
  int pelvis_body, thigh_body[2], foot_body[2], toes_body[2];
  int shank_body[2];             // added by the walker module
} ct_walker_map;

enum { CT_POINT_HEEL = 0, CT_POINT_FOOT_BASE = 1, CT_POINT_TOE_BASE = 2, CT_POINT_TOE_TIP = 3 };

// Name of a point ("heel", "foot_base", "toe_base", "toe_tip").
const char* ct_walker_point_name(int point);

// Find every required name; CT_ERR_MODEL with a message listing what is missing.
ct_status ct_walker_map_init(ct_walker_map* map, const mjModel* m, char* err, int err_sz);

// qpos (nq) of a pose: the root at (pose->pelvis_pos + (0, 0, pelvis_z)) with the pelvis
// angles, every joint angle of the pose; joints the pose does not drive are set to their
// qpos0 (0 for the walker's hinges). Root orientation R = Rz(-pelvis_torsion) Rx(pelvis_list)
// Ry(pelvis_tilt) (intrinsic: heading, then list, then tilt; the encoding's rotz(-torsion)
// rotx(list), so torsion > 0 turns the pelvis clockwise seen from above, right hip back; list
// > 0 raises the left hip; tilt > 0 is anterior). Every joint's axis is chosen so that its
// qpos is the pose's angle with a + sign (see docs/walker.md).
void ct_walker_pose_qpos(const ct_walker_map* map, const mjModel* m, const ct_gait_pose* pose,
                         double pelvis_z, mjtNum* qpos);

#endif
