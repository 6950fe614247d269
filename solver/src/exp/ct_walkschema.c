// ct_walkschema.c: what a reader of a walk run.json needs and must not retype (ct_walkexp.h,
// `ct schema`): the gait-event constants and the metric parameters' defaults, every metric
// key with its label and unit, the correction modes, the readings with their values, and
// every option of the walk config from the option lists (the source of docs/experiments.md's
// table of keys, scripts/options_docs).
#include "ct/exp/ct_walkexp.h"

#include <stdio.h>
#include <string.h>

#include "ct/exp/ct_glassexp.h"
#include "ct/exp/ct_walkrig.h"
#include "ct/walk/ct_gaitevents.h"

#ifndef CT_SOURCE_DIR
#define CT_SOURCE_DIR "."
#endif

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

// the keys of a metric table (key, label, unit), in its order: run.json's "metrics"
// (ct_walk_metric_table), then a clip run's rig check (ct_rig_metric_table, ct_walkrig.h)
static cJSON* metrics_json(const ct_walk_metric_info* table, int n) {
  cJSON* list = cJSON_CreateArray();
  for (int i = 0; i < n; i++) {
    cJSON* o = cJSON_CreateObject();
    cJSON_AddStringToObject(o, "key", table[i].key);
    cJSON_AddStringToObject(o, "label", table[i].label);
    cJSON_AddStringToObject(o, "unit", table[i].unit);
    cJSON_AddItemToArray(list, o);
  }
  return list;
}

// the readings: each key's values, its default first, then the others in enum order
static cJSON* readings_json(void) {
  const ct_walk_def wd = ct_default_walk_def();
  cJSON* all = cJSON_CreateObject();
  const ct_opt* r;
  for (int i = 0; (r = ct_walkexp_reading_opt(i)) != NULL; i++) {
    int def = *(const int*)((const char*)&wd + r->offset);
    char key[64];
    cJSON* o = cJSON_CreateObject();
    cJSON* values = cJSON_AddArrayToObject(o, "values");
    cJSON_AddItemToArray(values, cJSON_CreateString(r->choices[def]));
    for (int k = 0; r->choices[k]; k++)
      if (k != def) cJSON_AddItemToArray(values, cJSON_CreateString(r->choices[k]));
    cJSON_AddStringToObject(o, "default", r->choices[def]);
    snprintf(key, sizeof(key), "correction.%s", r->key);
    cJSON_AddItemToObject(all, key, o);
  }
  return all;
}

typedef struct schema_list_ {
  const char* object;   // its object ("" the root)
  const ct_opt* table;
  const int* n;
  const void* dflt;     // the default definition it reads its defaults from
} schema_list;

// the lists as {object: rows}, the rows of two lists of one object joined in order; string
// defaults under the source tree given from it ("../shared/..." rather than a machine's path)
static cJSON* objects_json(const schema_list* lists, int n) {
  cJSON* all = cJSON_CreateObject();
  const size_t src = strlen(CT_SOURCE_DIR "/");
  for (int i = 0; i < n; i++) {
    cJSON* arr = cJSON_GetObjectItemCaseSensitive(all, lists[i].object);
    cJSON* rows = ct_opt_schema(lists[i].table, *lists[i].n, lists[i].dflt);
    cJSON* row;
    cJSON_ArrayForEach(row, rows) {
      cJSON* d = cJSON_GetObjectItemCaseSensitive(row, "default");
      if (cJSON_IsString(d) && !strncmp(d->valuestring, CT_SOURCE_DIR "/", src)) {
        char rel[1024];   // a copy: the new value must not overlap the old one
        snprintf(rel, sizeof(rel), "%s", d->valuestring + src);
        cJSON_SetValuestring(d, rel);
      }
    }
    if (!arr) {
      cJSON_AddItemToObject(all, lists[i].object, rows);
      continue;
    }
    while (cJSON_GetArraySize(rows) > 0)
      cJSON_AddItemToArray(arr, cJSON_DetachItemFromArray(rows, 0));
    cJSON_Delete(rows);
  }
  return all;
}

// every option of the walk and glass configs, per experiment and object (ct_opt.h), in the
// effective config's order, each with its default from the default definition
static cJSON* config_json(void) {
  static ct_walkexp_def d;
  static ct_glass_def g;
  const schema_list walk[] = {
      {"", ct_walkexp_options, &ct_walkexp_noptions, &d},
      {"walker", ct_walker_options, &ct_walker_noptions, &d.walker},
      {"coach", ct_walkexp_coach_options, &ct_walkexp_coach_noptions, &d},
      {"coach", ct_walkexp_gain_options, &ct_walkexp_gain_noptions, &d.boulic},
      {"coach", ct_walkexp_coach_tail_options, &ct_walkexp_coach_tail_noptions, &d},
      {"coach.blend", ct_walkexp_blend_options, &ct_walkexp_blend_noptions, &d.blend},
      {"coach.blend.a", ct_walkexp_blend_source_options, &ct_walkexp_blend_source_noptions,
       &d.blend.src[0]},
      {"coach.blend.a", ct_walkexp_gain_options, &ct_walkexp_gain_noptions, &d.blend.src[0].boulic},
      {"coach.blend.b", ct_walkexp_blend_source_options, &ct_walkexp_blend_source_noptions,
       &d.blend.src[1]},
      {"coach.blend.b", ct_walkexp_gain_options, &ct_walkexp_gain_noptions, &d.blend.src[1].boulic},
      {"correction", ct_walk_options, &ct_walk_noptions, &d.walk},
      {"correction.loop", ct_walk_loop_options, &ct_walk_loop_noptions, &d.walk},
      {"correction.grounder", ct_walk_grounder_options, &ct_walk_grounder_noptions, &d.walk},
      {"correction", ct_plant_switch_options, &ct_plant_switch_noptions, &d.plant},
      {"correction.plant", ct_plant_options, &ct_plant_noptions, &d.plant},
      {"terrain", ct_terrain_options, &ct_terrain_noptions, &d.terrain},
      {"metrics", ct_metrics_options, &ct_metrics_noptions, &d.metrics},
      {"dynamics", ct_dyn_options, &ct_dyn_noptions, &d.dyn},
      {"output", ct_walkexp_output_options, &ct_walkexp_output_noptions, &d},
  };
  const schema_list glass[] = {
      {"", ct_glass_options, &ct_glass_noptions, &g},
      {"coach", ct_glass_coach_options, &ct_glass_coach_noptions, &g},
  };
  cJSON* all = cJSON_CreateObject();
  d = ct_default_walkexp_def();
  g = ct_default_glass_def();
  cJSON_AddItemToObject(all, "walk", objects_json(walk, (int)(sizeof(walk) / sizeof(walk[0]))));
  cJSON_AddItemToObject(all, "glass",
                        objects_json(glass, (int)(sizeof(glass) / sizeof(glass[0]))));
  return all;
}

cJSON* ct_walkexp_schema(void) {
  cJSON* schema = cJSON_CreateObject();
  cJSON* modes = cJSON_CreateArray();
  for (int i = 0; ct_walk_mode_names[i]; i++)
    cJSON_AddItemToArray(modes, cJSON_CreateString(ct_walk_mode_names[i]));
  cJSON_AddItemToObject(schema, "events", events_json());
  cJSON_AddItemToObject(schema, "metrics", metrics_json(ct_walk_metric_table, CT_WALK_NMETRICS));
  cJSON_AddItemToObject(schema, "rig_metrics",   // clip runs only
                        metrics_json(ct_rig_metric_table, CT_RIG_NMETRICS));
  cJSON_AddItemToObject(schema, "modes", modes);
  cJSON_AddItemToObject(schema, "readings", readings_json());
  cJSON_AddItemToObject(schema, "config", config_json());
  return schema;
}
