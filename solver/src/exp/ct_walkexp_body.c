// ct_walkexp_body.c: the walker's body in the walk config (ct_walkexp_int.h): walker.body
// ("clip", the default for a BVH coach: the walker takes the clip's own segments through
// ct_body.h; "model", the height's fractions), the check of a height given beside a clip body,
// and the segments used in the effective config (docs/walker.md, "The body from the clip").
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ct/walk/ct_body.h"
#include "ct_walkexp_int.h"

// the config's walker object, or NULL
static const cJSON* walker_node(const ct_cfg_obj* root) {
  const cJSON* w = root->node ? cJSON_GetObjectItemCaseSensitive(root->node, "walker") : NULL;
  return cJSON_IsObject(w) ? w : NULL;
}

void ct_walkexp_read_body(ct_cfg* c, ct_cfg_obj* root, ct_walkexp_def* def) {
  const cJSON* w = walker_node(root);
  int given = w && cJSON_GetObjectItemCaseSensitive(w, "body");
  if (c->failed) return;
  if (!given && def->source == CT_COACH_BVH && !def->model[0])
    def->walker.body = CT_WALKER_BODY_CLIP;
  if (def->walker.body == CT_WALKER_BODY_CLIP && def->source != CT_COACH_BVH)
    ct_cfg_error(c, "$.walker.body", "\"clip\" needs coach.source \"bvh\" (source is \"%s\")",
                 ct_coach_source_names[def->source]);
  else if (def->walker.body == CT_WALKER_BODY_CLIP && def->model[0])
    ct_cfg_error(c, "$.walker.body", "\"clip\" builds the generated walker: model is \"%s\"",
                 def->model);
  else if (def->walker.body != CT_WALKER_BODY_CLIP && w &&
           cJSON_GetObjectItemCaseSensitive(w, "segments"))
    ct_cfg_error(c, "$.walker.segments",
                 "the segments are the clip's (walker.body \"clip\"), recomputed from it; "
                 "body \"model\" takes the height's fractions");
}

void ct_walkexp_clip_body(ct_cfg* c, ct_walkexp_def* def, const ct_bvh* b, const ct_bvhskel* sk) {
  ct_body_lengths L;
  char err[512];
  if (c->failed || def->walker.body != CT_WALKER_BODY_CLIP) return;
  if (ct_body_from_bvh(&L, b, sk, err, (int)sizeof(err)) != CT_OK ||
      ct_body_walker(&L, &def->walker, err, (int)sizeof(err)) != CT_OK) {
    ct_cfg_error(c, "$.walker.body", "%s: %s", def->bvh, err);
    return;
  }
  // a segment that took the model's (err): not said yet; the effective config's segments
  // hold the lengths used (HELPER_NOTES: a diagnostics entry is to come)
  // the other coaches' lengths follow the height, as read_coach set them
  def->boulic.height = def->walker.height;
  def->gaitdata.leg_length = CT_WALKER_F_LEG * def->walker.height;
}

void ct_walkexp_check_body_height(ct_cfg* c, ct_cfg_obj* root, const ct_walkexp_def* def) {
  const cJSON* w = walker_node(root);
  const cJSON* h = w ? cJSON_GetObjectItemCaseSensitive(w, "height") : NULL;
  double H = def->walker.height;
  // a height given must be the clip's (an effective config read back gives it exactly)
  if (c->failed || def->walker.body != CT_WALKER_BODY_CLIP || !cJSON_IsNumber(h)) return;
  if (fabs(h->valuedouble - H) > 1e-9 * H)
    ct_cfg_error(c, "$.walker.height",
                 "%g m, but walker.body \"clip\" takes the clip's stature, %.6g m (its thigh + "
                 "shank / %g); leave height out, or give walker.body \"model\"",
                 h->valuedouble, H, CT_WALKER_F_LEG);
}

void ct_walkexp_body_json(cJSON* walker, const ct_walkexp_def* d) {
  cJSON* seg;
  if (!walker || !ct_walker_segments_given(&d->walker.segments)) return;
  seg = cJSON_AddObjectToObject(walker, "segments");
  for (int i = 0; seg && i < CT_WALKER_NSEGMENTS; i++)
    cJSON_AddNumberToObject(seg, ct_walker_segment_keys[i],
                            ct_walker_segment_carray(&d->walker.segments)[i]);
}
