// ct_walkexp_bvh.c: the BVH coach's keys of the walk config (ct_walkexp_int.h): the clip, its
// start ("auto": after a reference pose), the joints named per role, the check that the clip
// holds a humanoid and the run, and the run's warnings of one that looks like none
// (docs/coach-bvh.md).
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/walk/ct_walkcoach.h"
#include "ct_walkexp_int.h"

ct_bvhcoach_def ct_walkexp_bvhcoach_def(const ct_walkexp_def* d) {
  ct_bvhcoach_def bd = ct_default_bvhcoach_def();
  bd.start = d->bvh_start;
  bd.leg_length = CT_WALKER_F_LEG * d->walker.height;
  bd.own_size = d->walker.body == CT_WALKER_BODY_CLIP;   // the clip's body: the clip's size
  bd.skel = d->bvh_map;
  bd.ground = d->bvh_ground;
  return bd;
}

void ct_walkexp_read_bvh(ct_cfg* c, ct_cfg_obj* coach, ct_walkexp_def* def) {
  const cJSON* start = coach->node ? cJSON_GetObjectItemCaseSensitive(coach->node, "bvh_start") : NULL;
  ct_cfg_obj map;
  ct_cfg_string(c, coach, "bvh", def->bvh, (int)sizeof(def->bvh));
  if (cJSON_IsString(start) && !c->failed) {
    ct_cfg_accept(coach, "bvh_start");
    if (strcmp(start->valuestring, "auto") != 0)
      ct_cfg_error(c, "$.coach.bvh_start", "'%s' is neither a number of s nor \"auto\"",
                   start->valuestring);
    def->bvh_start = CT_BVHCOACH_START_AUTO;
  } else {
    ct_cfg_number(c, coach, "bvh_start", &def->bvh_start, 0, 3600);
  }
  ct_cfg_object(c, coach, "bvh_map", &map);
  for (int r = 0; r < CT_BVHROLE_N; r++)
    ct_cfg_string(c, &map, ct_bvhrole_names[r], def->bvh_map.map[r], (int)sizeof(def->bvh_map.map[r]));
  ct_cfg_finish(c, &map);
}

// a message of the coach's init at its JSON path: the map's ("... bvh_map.ROLE: ..."), else
// the clip's
static void init_error(ct_cfg* c, const char* err) {
  const char* m = strstr(err, "bvh_map");
  char path[96];
  if (m && (m[7] == '.' || m[7] == ':')) {
    size_t n = strcspn(m, ":");
    snprintf(path, sizeof(path), "$.coach.%.*s", (int)(n < 60 ? n : 60), m);
    ct_cfg_error(c, path, "%s", err);
  } else {
    ct_cfg_error(c, "$.coach.bvh", "%s", err);
  }
}

void ct_walkexp_check_bvh(ct_cfg* c, ct_walkexp_def* def, int duration_clip) {
  char err[2048];
  ct_bvh* b;
  ct_bvhcoach* bc;
  ct_bvhcoach_def bd;
  if (c->failed || def->source != CT_COACH_BVH) return;
  b = (ct_bvh*)calloc(1, sizeof(*b));
  bc = (ct_bvhcoach*)calloc(1, sizeof(*bc));
  if (!b || !bc) {
    ct_cfg_error(c, "$.coach.bvh", "out of memory");
    goto end;
  }
  bd = ct_walkexp_bvhcoach_def(def);
  if (ct_bvh_load(b, def->bvh, err, (int)sizeof(err)) != CT_OK) {
    ct_cfg_error(c, "$.coach.bvh", "%s", err);
  } else if (def->bvh_start != CT_BVHCOACH_START_AUTO && !(def->bvh_start < ct_bvh_duration(b))) {
    ct_cfg_error(c, "$.coach.bvh_start", "%g s is not inside the clip %s (%g s)",
                 def->bvh_start, def->bvh, ct_bvh_duration(b));
  } else if (ct_bvhcoach_init(bc, b, &bd, err, (int)sizeof(err)) != CT_OK) {
    init_error(c, err);
  } else if (ct_walkexp_clip_body(c, def, b, &bc->skel), c->failed) {
    // (the body's error is said)
  } else if (duration_clip && !(bc->duration >= CT_WALKEXP_DURATION_MIN &&
                                 bc->duration <= CT_WALKEXP_DURATION_MAX)) {
    // the clip's length is a duration too: the same bounds as a number given
    ct_cfg_error(c, "$.duration",
                 "\"clip\": the clip %s runs %.6g s after coach.bvh_start, %s than a run can be "
                 "(%g s); give a number of s", def->bvh, bc->duration,
                 bc->duration < CT_WALKEXP_DURATION_MIN ? "shorter" : "longer",
                 bc->duration < CT_WALKEXP_DURATION_MIN ? CT_WALKEXP_DURATION_MIN
                                                        : CT_WALKEXP_DURATION_MAX);
  } else if (duration_clip) {
    def->duration = bc->duration;
  } else if (def->duration > bc->duration + 1e-9) {
    ct_cfg_error(c, "$.duration",
                 "%g s is longer than the BVH clip after coach.bvh_start: %g s (%s; \"duration\": "
                 "\"clip\" runs the whole clip)", def->duration, bc->duration, def->bvh);
  }
end:
  if (b) ct_bvh_free(b);
  free(b);
  free(bc);
}

void ct_walkexp_bvh_json(cJSON* coach, const ct_walkexp_def* d) {
  cJSON* map;
  cJSON_AddStringToObject(coach, "bvh", d->bvh);
  if (d->bvh_start == CT_BVHCOACH_START_AUTO) cJSON_AddStringToObject(coach, "bvh_start", "auto");
  else cJSON_AddNumberToObject(coach, "bvh_start", d->bvh_start);
  map = cJSON_AddObjectToObject(coach, "bvh_map");
  for (int r = 0; map && r < CT_BVHROLE_N; r++)
    if (d->bvh_map.map[r][0]) cJSON_AddStringToObject(map, ct_bvhrole_names[r], d->bvh_map.map[r]);
}

ct_status ct_walkexp_bvh_open(ct_bvh* b, ct_bvhcoach* bc, const ct_walkexp_def* def, int nframes,
                              char* err, int err_sz) {
  ct_bvhcoach_def bd = ct_walkexp_bvhcoach_def(def);
  ct_status s;
  if ((s = ct_bvh_load(b, def->bvh, err, err_sz)) != CT_OK ||
      (s = ct_bvhcoach_init(bc, b, &bd, err, err_sz)) != CT_OK)
    return s;
  if ((double)(nframes - 1) / def->fps > bc->duration + 1e-9) {
    snprintf(err, (size_t)err_sz,
             "$.duration: %g s is longer than the BVH clip after coach.bvh_start: %g s (%s)",
             def->duration, bc->duration, def->bvh);
    return CT_ERR_RANGE;
  }
  // a skeleton that looks like no humanoid: said on stderr, quiet or not, as run.json's
  // diagnostics.bvh_skeleton.warnings holds it; the run goes on
  for (int w = 0; w < CT_BVHWARN_N; w++)
    if (bc->skel.warnings & (1u << w))
      fprintf(stderr, "walk: warning: %s: %s: %s\n", b->file, ct_bvhwarn_codes[w], bc->skel.warning[w]);
  return CT_OK;
}

ct_status ct_walkexp_bvh_calibrate(const mjModel* m, const ct_bvhcoach* bc, int nsamples,
                                   double floor_z, double* pelvis_z, char* err, int err_sz) {
  const ct_bvh* b = bc->bvh;
  int first = (int)ceil(bc->t0 / b->frame_time - 1e-9), n = b->nframe - first, k = 0;
  unsigned char* flat = (unsigned char*)malloc((size_t)(n > 0 ? n : 1));
  double* t = (double*)malloc(sizeof(double) * (size_t)(2 * (n > 0 ? n : 1)));
  int* side = (int*)malloc(sizeof(int) * (size_t)(2 * (n > 0 ? n : 1)));
  ct_status s;
  if (!flat || !t || !side) {
    free(flat), free(t), free(side);
    return CT_ERR_NOMEM;
  }
  for (int sd = 0; sd < 2 && n > 0; sd++) {
    if (ct_bvhcoach_flat_frames(bc, sd, flat, n) <= 0) continue;
    for (int f = 0; f < n; f++) {
      double tc = (first + f) * b->frame_time - bc->t0;
      if (!flat[f] || tc < 0 || tc > bc->duration) continue;
      t[k] = tc;
      side[k++] = sd;
    }
  }
  s = k > 0 ? ct_walkcoach_calibrate_stance(m, ct_bvhcoach_pose_fn, bc, t, side, k, floor_z,
                                            pelvis_z, err, err_sz)
            : ct_walkcoach_calibrate(m, ct_bvhcoach_pose_fn, bc, bc->duration, nsamples, floor_z,
                                     pelvis_z, err, err_sz);
  free(flat), free(t), free(side);
  return s;
}
