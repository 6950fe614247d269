// ct_bvhskel_json.c: a found skeleton as JSON (ct_bvhskel.h), for `ct bvh-info --json` and the
// run.json of a BVH run.
#include <cjson/cJSON.h>
#include <math.h>

#include "ct/base/ct_clock.h"
#include "ct_bvhskel_int.h"

const char* ct_bvhskel_nearest_axis(const double v[3]) {
  int axis = 0;
  for (int i = 1; i < 3; i++)
    if (fabs(v[i]) > fabs(v[axis])) axis = i;
  return ct_bvhskel_axis_name(axis, v[axis] >= 0 ? 1 : -1);
}

static cJSON* vec(const double v[3]) {
  cJSON* a = cJSON_CreateArray();
  for (int i = 0; a && i < 3; i++) cJSON_AddItemToArray(a, cJSON_CreateNumber(v[i]));
  return a;
}

static void add_roles(cJSON* roles, const ct_bvhskel* sk, const ct_bvh* b) {
  for (int r = 0; r < CT_BVHROLE_N; r++) {
    cJSON* o = cJSON_AddObjectToObject(roles, ct_bvhrole_names[r]);
    if (!o) return;
    if (sk->joint[r] >= 0) {
      cJSON_AddStringToObject(o, "joint", b->joint[sk->joint[r]].name);
      cJSON_AddStringToObject(o, "carrier", b->joint[sk->carrier[r]].name);
    } else {
      cJSON_AddNullToObject(o, "joint");
      cJSON_AddNullToObject(o, "carrier");
    }
    // from_map: the role came from coach.bvh_map (else found by shape); name_agrees: the
    // joint's name says that role (a name need not, and is never required to)
    cJSON_AddBoolToObject(o, "from_map", sk->named[r]);
    cJSON_AddBoolToObject(o, "name_agrees", sk->name_agrees[r]);
    cJSON_AddStringToObject(o, "why", sk->why[r]);
  }
}

cJSON* ct_bvhskel_json(const ct_bvhskel* sk, const ct_bvh* b) {
  cJSON* o = cJSON_CreateObject();
  cJSON *u, *roles, *warnings;
  if (!o) return NULL;
  cJSON_AddStringToObject(o, "file", b->file);
  cJSON_AddNumberToObject(o, "frames", b->nframe);
  cJSON_AddNumberToObject(o, "frame_time_s", b->frame_time);
  cJSON_AddNumberToObject(o, "fps", 1.0 / b->frame_time);
  cJSON_AddNumberToObject(o, "duration_s", ct_bvh_duration(b));
  cJSON_AddNumberToObject(o, "joints", b->njoint);
  cJSON_AddNumberToObject(o, "channels", b->nchannel);
  if ((u = cJSON_AddObjectToObject(o, "unit"))) {
    cJSON_AddStringToObject(u, "guess", ct_bvhskel_units[sk->unit].name);
    cJSON_AddNumberToObject(u, "metres_per_unit", ct_bvhskel_units[sk->unit].metres);
    cJSON_AddNumberToObject(u, "leg_units", sk->leg);
    cJSON_AddNumberToObject(u, "leg_m", sk->leg * ct_bvhskel_units[sk->unit].metres);
  }
  cJSON_AddStringToObject(o, "up", ct_bvhskel_axis_name(sk->up_axis, sk->up_sign));
  cJSON_AddNumberToObject(o, "up_deviation_deg", sk->up_deviation * 180 / CT_PI);
  cJSON_AddStringToObject(o, "facing", ct_bvhskel_nearest_axis(sk->facing));
  cJSON_AddItemToObject(o, "facing_vector", vec(sk->facing));
  cJSON_AddNumberToObject(o, "left_right_agreement", sk->lr_agreement);
  cJSON_AddNumberToObject(o, "reference_frames", sk->ref_frames);
  cJSON_AddNumberToObject(o, "auto_start_s", sk->ref_frames * b->frame_time);
  cJSON_AddStringToObject(o, "reference_why", sk->ref_why);
  cJSON_AddBoolToObject(o, "has_toes", sk->has_toe[0] && sk->has_toe[1]);
  cJSON_AddBoolToObject(o, "has_upper_body", sk->has_upper);
  if ((roles = cJSON_AddObjectToObject(o, "roles"))) add_roles(roles, sk, b);
  if ((warnings = cJSON_AddArrayToObject(o, "warnings")))
    for (int w = 0; w < CT_BVHWARN_N; w++) {
      cJSON* e;
      if (!(sk->warnings & (1u << w)) || !(e = cJSON_CreateObject())) continue;
      cJSON_AddStringToObject(e, "code", ct_bvhwarn_codes[w]);
      cJSON_AddStringToObject(e, "text", sk->warning[w]);
      cJSON_AddItemToArray(warnings, e);
    }
  return o;
}
