// ct_gait_pose.h: a model-independent walking pose, the output of the walking coaches
// (ct_boulic.h, ct_gaitdata.h) and the input of the walker's mapping to qpos (ct_walker.h).
// SI units: metres and radians. Axes: x forward, y left, z up. Index 0 = right, 1 = left.
// Sign conventions are those of shared/docs/walking-model.md ("Sign conventions of the
// encoding"): hip_flex > 0 swings the thigh forward, knee_flex > 0 flexes the knee,
// ankle_flex > 0 is dorsiflexion, toe_flex > 0 lifts the toes (extension at the MTP joint).
#ifndef CT_GAIT_POSE_H
#define CT_GAIT_POSE_H

enum { CT_RIGHT = 0, CT_LEFT = 1 };

// Hip height over body height of the walking model (Ht = 0.491 H, shared/docs/walking-model.md):
// the body proportion that the coaches share with the walker, whose thigh + shank it is
// (walk/ct_walker.h: CT_WALKER_F_LEG; tests/test_walker.c checks they agree).
#define CT_GAIT_HT_RATIO 0.491

typedef struct ct_gait_pose_ {
  double pelvis_pos[3];     // m: x = progression (V t + oscillation), y lateral, z vertical
                            // oscillation only (the walker adds its pelvis height)
  double pelvis_tilt;       // rad, pelvis segment forward/back (about y; > 0 = anterior tilt);
                            // hip angles are relative to the pelvis
  double pelvis_list;       // rad, side to side (about x)
  double pelvis_torsion;    // rad, about the vertical
  double trunk_tilt;        // rad, upper body forward tilt relative to the pelvis (lumbar)
  double thorax_torsion;    // rad, upper body about the vertical relative to the pelvis
  double hip_flex[2];       // rad, thigh forward
  double hip_abd[2];        // rad, abduction (thigh away from the midline)
  double hip_rot[2];        // rad, external rotation (foot opening)
  double knee_flex[2];      // rad
  double ankle_flex[2];     // rad, dorsiflexion
  double ankle_inv[2];      // rad, inversion about the foot's long axis
  double toe_flex[2];       // rad, toe extension
  double shoulder_flex[2];  // rad, arm forward
  double elbow_flex[2];     // rad
  double phase;             // right-leg phase in [0,1), 0 at right heel strike
} ct_gait_pose;

#endif
