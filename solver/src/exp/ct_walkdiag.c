// ct_walkdiag.c: diagnostics of a walk run's methods for run.json (ct_walkexp_int.h).
#include "ct_walkexp_int.h"

cJSON* ct_walkexp_kovar_json(const ct_kovar* kv, const ct_plant_plan* plan) {
  cJSON* o = cJSON_CreateObject();
  cJSON* arr;
  cJSON_AddNumberToObject(o, "plants_right", kv->nplant[0]);
  cJSON_AddNumberToObject(o, "plants_left", kv->nplant[1]);
  cJSON_AddNumberToObject(o, "constrained_pairs", kv->constrained);
  cJSON_AddNumberToObject(o, "missed_pairs", kv->missed);
  cJSON_AddNumberToObject(o, "miss_max_m", kv->miss_max);
  cJSON_AddNumberToObject(o, "root_adjust_max_m", kv->root_max);
  arr = cJSON_AddArrayToObject(o, "plants");
  for (int side = 0; side < 2; side++)
    for (int p = 0; p < kv->nplant[side]; p++) {
      cJSON* e = cJSON_CreateObject();
      cJSON_AddStringToObject(e, "foot", side ? "left" : "right");
      cJSON_AddNumberToObject(e, "on_s", plan->on[side][p]);
      cJSON_AddNumberToObject(e, "off_s", plan->off[side][p]);
      cJSON_AddItemToObject(e, "target_m", cJSON_CreateDoubleArray(kv->target[side][p], 3));
      cJSON_AddItemToArray(arr, e);
    }
  return o;
}

// the plan's plants and root offset, and the steps that held them (diagnostics)
cJSON* ct_walkexp_plant_json(const ct_plant_plan* p, const ct_walk_diag* dg) {
  cJSON* o = cJSON_CreateObject();
  cJSON* legs = cJSON_AddArrayToObject(o, "legs");
  for (int s = 0; s < 2; s++) {
    cJSON* leg = cJSON_CreateObject();
    cJSON_AddStringToObject(leg, "leg", s == 0 ? "right" : "left");
    cJSON_AddNumberToObject(leg, "plants", p->n[s]);
    cJSON_AddNumberToObject(leg, "plants_dropped", p->dropped[s]);
    cJSON_AddNumberToObject(leg, "planted_fraction", p->planted_fraction[s]);
    cJSON_AddNumberToObject(leg, "plant_steps", (double)dg->plant_steps[s]);
    cJSON_AddNumberToObject(leg, "plant_holds", (double)dg->plant_holds[s]);
    cJSON_AddNumberToObject(leg, "flats", p->nflat[s]);
    cJSON_AddNumberToObject(leg, "flat_fraction", p->flat_fraction[s]);
    cJSON_AddNumberToObject(leg, "flat_steps", (double)dg->flat_steps[s]);
    cJSON_AddItemToArray(legs, leg);
  }
  cJSON_AddNumberToObject(o, "pelvis_offset_min_mm", 1e3 * p->offset_min);
  cJSON_AddNumberToObject(o, "pelvis_offset_max_mm", 1e3 * p->offset_max);
  return o;
}
