// ct_glassmodel.c: the glass-holding arm's MJCF and names (ct_glassmodel.h, docs/glass.md).
#include "ct/glass/ct_glassmodel.h"

#include <math.h>
#include <stdio.h>

#include "ct/kin/ct_model.h"

const char* const ct_glass_joint_names[CT_GLASS_NJOINT] = {
    "shoulder_flex", "shoulder_abd", "shoulder_rot", "elbow",
    "pronation",     "wrist_flex",   "wrist_dev"};

// ---------------------------------------------------------------- the model

ct_glass_arm_def ct_default_glass_arm_def(void) {
  ct_glass_arm_def d;
  d.upper_arm = 0.30;
  d.forearm = 0.26;
  d.hand = 0.08;
  d.glass_radius = 0.035;
  d.glass_height = 0.12;
  return d;
}

static int positive(double x) { return isfinite(x) && x > 0; }

ct_status ct_glass_xml(const ct_glass_arm_def* def, char* buf, int buf_sz) {
  int n;
  if (!def || !buf || buf_sz < 1) return CT_ERR_ARG;
  if (!positive(def->upper_arm) || !positive(def->forearm) || !positive(def->hand) ||
      !positive(def->glass_radius) || !positive(def->glass_height))
    return CT_ERR_RANGE;
  // kinematic model only: no contacts, the geoms give the inertias MuJoCo needs to compile
  n = snprintf(
      buf, (size_t)buf_sz,
      "<mujoco model=\"glass_arm\">\n"
      "  <compiler angle=\"radian\"/>\n"
      "  <default><geom contype=\"0\" conaffinity=\"0\" density=\"1000\"/>"
      "<joint type=\"hinge\" limited=\"false\"/></default>\n"
      "  <worldbody>\n"
      "    <body name=\"upper_arm\" pos=\"0 0 1.4\">\n"
      "      <joint name=\"shoulder_flex\" axis=\"0 1 0\"/>\n"
      "      <joint name=\"shoulder_abd\" axis=\"1 0 0\"/>\n"
      "      <joint name=\"shoulder_rot\" axis=\"0 0 1\"/>\n"
      "      <geom type=\"capsule\" fromto=\"0 0 0 0 0 %.9g\" size=\"0.04\"/>\n"
      "      <body name=\"forearm\" pos=\"0 0 %.9g\">\n"
      "        <joint name=\"elbow\" axis=\"0 1 0\"/>\n"
      "        <joint name=\"pronation\" axis=\"1 0 0\"/>\n"
      "        <geom type=\"capsule\" fromto=\"0 0 0 %.9g 0 0\" size=\"0.035\"/>\n"
      "        <body name=\"hand\" pos=\"%.9g 0 0\">\n"
      "          <joint name=\"wrist_flex\" axis=\"0 1 0\"/>\n"
      "          <joint name=\"wrist_dev\" axis=\"0 0 1\"/>\n"
      "          <geom type=\"box\" pos=\"%.9g 0 0\" size=\"%.9g 0.012 0.04\"/>\n"
      "          <body name=\"glass\" pos=\"%.9g 0 0\">\n"
      "            <geom type=\"cylinder\" size=\"%.9g %.9g\" density=\"300\" rgba=\"0.6 0.8 1 0.5\"/>\n"
      "            <site name=\"glass\" pos=\"0 0 0\" size=\"0.01\"/>\n"
      "          </body>\n"
      "        </body>\n"
      "      </body>\n"
      "    </body>\n"
      "  </worldbody>\n"
      "</mujoco>\n",
      -def->upper_arm, -def->upper_arm, def->forearm, def->forearm, 0.5 * def->hand,
      0.5 * def->hand, def->hand + def->glass_radius, def->glass_radius,
      0.5 * def->glass_height);
  return (n < 0 || n >= buf_sz) ? CT_ERR_SIZE : CT_OK;
}

mjModel* ct_glass_load(const ct_glass_arm_def* def, char* err, int err_sz) {
  char xml[4096];
  ct_status s = ct_glass_xml(def, xml, (int)sizeof(xml));
  if (s != CT_OK) {
    snprintf(err, (size_t)err_sz, "glass arm: %s", ct_strerror(s));
    return NULL;
  }
  return ct_model_from_string(xml, err, err_sz);
}

// ---------------------------------------------------------------- the names

ct_status ct_glass_map_init(ct_glass_map* map, const mjModel* m, char* err, int err_sz) {
  if (!map || !m) return CT_ERR_ARG;
  map->site = mj_name2id(m, mjOBJ_SITE, "glass");
  map->hand_body = mj_name2id(m, mjOBJ_BODY, "hand");
  if (map->site < 0 || map->hand_body < 0) {
    snprintf(err, (size_t)err_sz, "model has no %s", map->site < 0 ? "site 'glass'" : "body 'hand'");
    return CT_ERR_MODEL;
  }
  for (int j = 0; j < CT_GLASS_NJOINT; j++) {
    int id = mj_name2id(m, mjOBJ_JOINT, ct_glass_joint_names[j]);
    if (id < 0 || m->jnt_type[id] != mjJNT_HINGE) {
      snprintf(err, (size_t)err_sz, "model has no hinge '%s'", ct_glass_joint_names[j]);
      return CT_ERR_MODEL;
    }
    map->qadr[j] = m->jnt_qposadr[id];
  }
  if (ct_chain_from_joints(&map->chain, m, ct_glass_joint_names, CT_GLASS_NJOINT, err,
                           err_sz) != CT_OK)
    return CT_ERR_MODEL;
  return CT_OK;
}
