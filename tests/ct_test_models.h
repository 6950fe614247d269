// ct_test_models.h: small inline MJCF models shared by the tests (load them with
// ct_model_from_string). Lengths in metres, angles in radians, no gravity (kinematics only).
#ifndef CT_TEST_MODELS_H
#define CT_TEST_MODELS_H

// A free-floating torso with an arm (ball shoulder, hinge elbow about z, hinge wrist about y)
// ending at site "tip", and a side branch with a slide joint that moves no arm point.
// dofs: root 0-5, shoulder 6-8, elbow 9, wrist 10, side 11 (nq = 14, nv = 12).
static const char* const CT_MODEL_TREE =
    "<mujoco model='tree'>"
    "  <compiler angle='radian'/>"
    "  <option gravity='0 0 0'/>"
    "  <worldbody>"
    "    <body name='torso' pos='0 0 1'>"
    "      <joint name='root' type='free'/>"
    "      <geom type='sphere' size='0.1'/>"
    "      <body name='upper' pos='0.1 0.05 0.2'>"
    "        <joint name='shoulder' type='ball'/>"
    "        <geom type='capsule' fromto='0 0 0 0.3 0 0' size='0.03'/>"
    "        <body name='lower' pos='0.3 0 0'>"
    "          <joint name='elbow' type='hinge' axis='0 0 1'/>"
    "          <geom type='capsule' fromto='0 0 0 0.25 0 0' size='0.025'/>"
    "          <body name='hand' pos='0.25 0 0'>"
    "            <joint name='wrist' type='hinge' axis='0 1 0'/>"
    "            <geom type='box' size='0.04 0.02 0.01' pos='0.04 0 0'/>"
    "            <site name='tip' pos='0.08 0.01 0.02'/>"
    "          </body>"
    "        </body>"
    "      </body>"
    "      <body name='other' pos='-0.1 0 0'>"
    "        <joint name='side' type='slide' axis='1 0 0'/>"
    "        <geom type='sphere' size='0.02'/>"
    "      </body>"
    "    </body>"
    "  </worldbody>"
    "</mujoco>";

// A planar 3-link leg (hip, knee, ankle hinges about y) hanging from a free pelvis at 1 m
// above a floor plane at z = 0. Thigh and shin 0.45 m, foot sites "heel" and "toe" 0.05 m
// below the ankle: the straight leg puts them at z = 0.05, the leg reaches 0.95 m.
// dofs: root 0-5, hip 6, knee 7, ankle 8 (nq = 10, nv = 9).
static const char* const CT_MODEL_LEG =
    "<mujoco model='leg3'>"
    "  <compiler angle='radian'/>"
    "  <option gravity='0 0 0'/>"
    "  <worldbody>"
    "    <geom name='floor' type='plane' size='2 2 0.1'/>"
    "    <body name='pelvis' pos='0 0 1'>"
    "      <joint name='root' type='free'/>"
    "      <geom type='sphere' size='0.05'/>"
    "      <body name='thigh' pos='0 0 0'>"
    "        <joint name='hip' type='hinge' axis='0 1 0'/>"
    "        <geom type='capsule' fromto='0 0 0 0 0 -0.45' size='0.04'/>"
    "        <body name='shin' pos='0 0 -0.45'>"
    "          <joint name='knee' type='hinge' axis='0 1 0'/>"
    "          <geom type='capsule' fromto='0 0 0 0 0 -0.45' size='0.035'/>"
    "          <body name='foot' pos='0 0 -0.45'>"
    "            <joint name='ankle' type='hinge' axis='0 1 0'/>"
    "            <geom type='box' size='0.08 0.03 0.02' pos='0.04 0 -0.03'/>"
    "            <site name='heel' pos='-0.03 0 -0.05'/>"
    "            <site name='toe' pos='0.12 0 -0.05'/>"
    "          </body>"
    "        </body>"
    "      </body>"
    "    </body>"
    "  </worldbody>"
    "</mujoco>";

#endif
