// ct_walkschema.c: what a reader of a walk run.json needs and must not retype (ct_walkexp.h,
// `ct schema`): the gait-event constants and the metric parameters' defaults, every metric
// key with its label and unit, the correction modes, the readings with their values.
#include "ct/exp/ct_walkexp.h"

#include "ct/walk/ct_gaitevents.h"

// the event rule's constants, and the defaults of the parameters a config may change
static cJSON* events_json(void) {
  const ct_metrics_def md = ct_default_metrics_def();
  cJSON* ev = cJSON_CreateObject();
  cJSON_AddNumberToObject(ev, "min_stance_s", CT_GAIT_MIN_STANCE_S);
  cJSON_AddNumberToObject(ev, "min_swing_s", CT_GAIT_MIN_SWING_S);
  cJSON_AddNumberToObject(ev, "match_s", CT_GAIT_MATCH_S);
  cJSON_AddNumberToObject(ev, "contact_height_m", md.contact_height);
  cJSON_AddNumberToObject(ev, "window_s", md.window);
  cJSON_AddNumberToObject(ev, "band_top_m", md.band_top);
  cJSON_AddNumberToObject(ev, "band_bottom_m", md.band_bottom);
  cJSON_AddNumberToObject(ev, "lag_threshold_m", CT_GAIT_LAG_THRESHOLD_M);
  cJSON_AddNumberToObject(ev, "lag_span_s", CT_GAIT_LAG_SPAN_S);
  return ev;
}

// every key of run.json's "metrics", in its order
static cJSON* metrics_json(void) {
  cJSON* list = cJSON_CreateArray();
  for (int i = 0; i < CT_WALK_NMETRICS; i++) {
    const ct_walk_metric_info* mi = &ct_walk_metric_table[i];
    cJSON* o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "key", mi->key);
    cJSON_AddStringToObject(o, "label", mi->label);
    cJSON_AddStringToObject(o, "unit", mi->unit);
    cJSON_AddItemToArray(list, o);
  }
  return list;
}

// the readings: each key's values, its default first, then the others in enum order
static cJSON* readings_json(void) {
  const ct_walk_def wd = ct_default_walk_def();
  cJSON* all = cJSON_CreateObject();
  for (const ct_walkexp_reading* r = ct_walkexp_readings; r->key; r++) {
    int def = r->value(&wd);
    cJSON* o = cJSON_CreateObject();
    cJSON* values = cJSON_AddArrayToObject(o, "values");
    cJSON_AddItemToArray(values, cJSON_CreateString(r->names[def]));
    for (int i = 0; r->names[i]; i++)
      if (i != def) cJSON_AddItemToArray(values, cJSON_CreateString(r->names[i]));
    cJSON_AddStringToObject(o, "default", r->names[def]);
    cJSON_AddItemToObject(all, r->key, o);
  }
  return all;
}

cJSON* ct_walkexp_schema(void) {
  cJSON* schema = cJSON_CreateObject();
  cJSON* modes = cJSON_CreateArray();
  for (int i = 0; ct_walk_mode_names[i]; i++)
    cJSON_AddItemToArray(modes, cJSON_CreateString(ct_walk_mode_names[i]));
  cJSON_AddItemToObject(schema, "events", events_json());
  cJSON_AddItemToObject(schema, "metrics", metrics_json());
  cJSON_AddItemToObject(schema, "modes", modes);
  cJSON_AddItemToObject(schema, "readings", readings_json());
  return schema;
}
