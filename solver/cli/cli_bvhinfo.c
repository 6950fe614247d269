// ct bvh-info: what the BVH coach reads off a clip: its frames, unit, up axis, facing,
// reference-pose frames, the skeleton's roles with why, and its warnings (ct_bvhskel.h,
// docs/coach-bvh.md).
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_opts.h"
#include "ct/motion/ct_bvhskel.h"

static const ct_cli_opt opts[] = {
    {0, "json", NULL, "print the report as JSON (the run.json of a BVH run records it)"},
    {0, "map", "ROLE=JOINT", "name a role's joint, as coach.bvh_map does (repeatable)"},
};
#define NOPTS (int)(sizeof(opts) / sizeof(opts[0]))

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct bvh-info FILE.bvh [--json] [--map ROLE=JOINT ...]\n"
          "\n"
          "Read a BVH clip and find its humanoid skeleton the way the BVH coach does\n"
          "(coach.source \"bvh\"): the joint of each role (pelvis; per side thigh, knee, ankle,\n"
          "toe; trunk; per side shoulder, elbow, wrist) found by the hierarchy's shape, with the\n"
          "names as hints, and why; the file's up axis, where the skeleton faces, the unit\n"
          "guessed, and the leading frames that are a reference pose (T or A pose), which\n"
          "coach.bvh_start \"auto\" skips. A skeleton that looks like no humanoid (four\n"
          "legs, a spine far from upright) is still reported, with `warning: CODE: text`\n"
          "lines at the end (stdout; --json: the list \"warnings\"). Algorithm:\n"
          "docs/coach-bvh.md.\n"
          "\n"
          "options:\n");
  ct_cli_print_options(out, opts, NOPTS);
  fprintf(out,
          "\n"
          "exit status: 0 found (with or without warnings), 1 the file does not parse or\n"
          "holds no humanoid (the message names the role and its candidates), 2 usage error\n");
}

static int usage_error(const char* msg) { return ct_cli_usage_error("bvh-info", msg); }

// ROLE=JOINT into the definition's map; 0 on a bad role
static int add_map(ct_bvhskel_def* def, const char* arg) {
  const char* eq = strchr(arg, '=');
  char role[64];
  int r;
  if (!eq || eq == arg || (size_t)(eq - arg) >= sizeof(role) || strlen(eq + 1) >= CT_BVH_NAME_MAX)
    return 0;
  memcpy(role, arg, (size_t)(eq - arg));
  role[eq - arg] = 0;
  if ((r = ct_bvhrole_find(role)) < 0) return 0;
  snprintf(def->map[r], sizeof(def->map[r]), "%s", eq + 1);
  return 1;
}

static void print_text(const ct_bvhskel* sk, const ct_bvh* b) {
  printf("clip: %s\n", b->file);
  printf("frames: %d at %.6g fps (frame time %.6g s), %.4g s; %d joints, %d channels\n",
         b->nframe, 1.0 / b->frame_time, b->frame_time, ct_bvh_duration(b), b->njoint,
         b->nchannel);
  printf("unit: %s (guessed from the leg, hip to ankle %.4g units = %.3g m)\n",
         ct_bvhskel_units[sk->unit].name, sk->leg, sk->leg * ct_bvhskel_units[sk->unit].metres);
  printf("up: %s (the legs %.1f deg from it)\n", ct_bvhskel_axis_name(sk->up_axis, sk->up_sign),
         sk->up_deviation * 57.29577951308232);
  printf("facing: %s at frame %d (the feet's direction)\n", ct_bvhskel_nearest_axis(sk->facing),
         sk->ref_frames);
  printf("reference pose: %s\n", sk->ref_why);
  printf("bvh_start \"auto\": frame %d, %.6g s\n", sk->ref_frames, sk->ref_frames * b->frame_time);
  printf("roles:\n");
  for (int r = 0; r < CT_BVHROLE_N; r++)
    printf("  %-15s %-28s %s\n", ct_bvhrole_names[r],
           sk->joint[r] >= 0 ? b->joint[sk->joint[r]].name : "-", sk->why[r]);
  // the warnings last, on stdout with the rest of the report (as --json lists them)
  for (int w = 0; w < CT_BVHWARN_N; w++)
    if (sk->warnings & (1u << w)) printf("warning: %s: %s\n", ct_bvhwarn_codes[w], sk->warning[w]);
}

int ct_cli_bvhinfo(int argc, char** argv) {
  const char* path;
  int json, rc = 0;
  char err[CT_ERR_MSG_SZ];
  ct_bvhskel_def def = ct_default_bvhskel_def();
  ct_bvh* b;
  ct_bvhskel sk;
  ct_cli_args a;
  int rc_args = ct_cli_parse("bvh-info", opts, NOPTS, 1, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  path = a.npos ? a.pos[0] : NULL;
  json = ct_cli_get(opts, NOPTS, &a, "json") != NULL;
  for (int i = 0; i < a.ngiven; i++)   // every --map, in order
    if (!strcmp(opts[a.given_opt[i]].lng, "map") && !add_map(&def, a.given_val[i])) {
      fprintf(stderr, "ct bvh-info: --map needs ROLE=JOINT with ROLE one of:");
      for (int r = 0; r < CT_BVHROLE_N; r++) fprintf(stderr, " %s", ct_bvhrole_names[r]);
      fprintf(stderr, "\n");
      return usage_error(NULL);
    }
  if (!path) return usage_error("no FILE given");
  if (!(b = (ct_bvh*)calloc(1, sizeof(*b)))) return 1;
  if (ct_bvh_load(b, path, err, (int)sizeof(err)) != CT_OK ||
      ct_bvhskel_find(&sk, b, &def, err, (int)sizeof(err)) != CT_OK) {
    fprintf(stderr, "ct bvh-info: %s\n", err);
    rc = 1;
  } else if (json) {
    cJSON* o = ct_bvhskel_json(&sk, b);
    char* text = o ? cJSON_Print(o) : NULL;
    if (text) printf("%s\n", text);
    else rc = 1;
    cJSON_free(text);
    cJSON_Delete(o);
  } else {
    print_text(&sk, b);
  }
  ct_bvh_free(b);
  free(b);
  return rc;
}
