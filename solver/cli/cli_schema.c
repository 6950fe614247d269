// ct schema: the constants and names a reader of a walk run.json needs, as JSON on stdout
// (ct_walkexp_schema): the gait-event constants and the metric parameters' defaults, every
// metric key with its label and unit in run.json's order, the correction modes, the
// readings. scripts/figures.py reads them from here instead of typing them again.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/exp/ct_walkexp.h"
#include "ct/sweep/ct_sweep.h"

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct schema\n"
          "\n"
          "prints as JSON what a reader of a walk run.json must not retype:\n"
          "  events    the gait-event rule's constants (min_stance_s, min_swing_s, match_s,\n"
          "            lag_threshold_m, lag_span_s) and the defaults of the metric parameters\n"
          "            (contact_height_m, window_s, band_top_m, band_bottom_m)\n"
          "  metrics   every key of run.json's \"metrics\", in its order, with a label and a unit\n"
          "  modes     the values of correction.mode\n"
          "  readings  correction.goal_time, strict_switch, leave_inverse, verify: values (the\n"
          "            default first) and default\n"
          "  config    every key of the walk, glass and sweep configs, per object: its type,\n"
          "            default, range or choices, unit and doc (the option lists of ct_opt.h)\n"
          "\n"
          "exit status: 0 success, 1 runtime error, 2 usage error\n");
}

int ct_cli_schema(int argc, char** argv) {
  cJSON* schema;
  char* text;
  ct_cli_args a;
  int rc_args = ct_cli_parse("schema", NULL, 0, 0, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  schema = ct_walkexp_schema();
  if (schema) {   // the sweep config's keys: the sweep layer's, above the experiments
    cJSON* sweep = cJSON_AddObjectToObject(cJSON_GetObjectItemCaseSensitive(schema, "config"),
                                           "sweep");
    cJSON_AddItemToObject(sweep, "", ct_opt_schema(ct_sweep_options, ct_sweep_noptions, NULL));
  }
  text = schema ? cJSON_Print(schema) : NULL;
  cJSON_Delete(schema);
  if (!text) {
    fprintf(stderr, "ct schema: out of memory\n");
    return 1;
  }
  printf("%s\n", text);
  free(text);
  return fflush(stdout) == 0 ? 0 : 1;
}
