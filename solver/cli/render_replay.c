// render_replay.c: the replay of `ct render`. Runs are deterministic and run.json holds the
// metrics, not the motion, so the run is made again through ct_walkexp_run with a frame
// callback that keeps the coach's and the trainee's qpos of every frame; its metrics are then
// compared with the recorded ones (timings aside). docs/render.md.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "render.h"

static void record_frame(void* user, const mjModel* m, const mjData* coach,
                         const mjData* trainee, const ct_walk_frame* frame) {
  render_recorder* rec = (render_recorder*)user;
  mjtNum* q;
  if (m->nq != rec->nq) {
    rec->bad_nq = 1;
    return;
  }
  if (rec->count >= rec->cap) return;
  q = rec->qpos + (size_t)rec->count * 2 * (size_t)rec->nq;
  mju_copy(q + CT_BODY_TRAINEE * rec->nq, trainee->qpos, rec->nq);
  mju_copy(q + CT_BODY_COACH * rec->nq, coach->qpos, rec->nq);
  rec->frames[rec->count++] = *frame;
}

// a and b equal, numbers within a relative 1e-9 (a rebuilt program may round differently)
static int json_close(const cJSON* a, const cJSON* b) {
  if (cJSON_IsNumber(a) && cJSON_IsNumber(b)) {
    double x = a->valuedouble, y = b->valuedouble, s = fabs(x) > fabs(y) ? fabs(x) : fabs(y);
    return fabs(x - y) <= 1e-9 * (s > 1 ? s : 1);
  }
  if (cJSON_IsObject(a) && cJSON_IsObject(b)) {
    if (cJSON_GetArraySize(a) != cJSON_GetArraySize(b)) return 0;
    for (const cJSON* x = a->child; x; x = x->next)
      if (!json_close(x, cJSON_GetObjectItemCaseSensitive(b, x->string))) return 0;
    return 1;
  }
  if (cJSON_IsArray(a) && cJSON_IsArray(b)) {
    const cJSON *x = a->child, *y = b->child;
    for (; x && y; x = x->next, y = y->next)
      if (!json_close(x, y)) return 0;
    return !x && !y;
  }
  return a && b && cJSON_Compare(a, b, 1);
}

// remove the timings (not deterministic) from a metrics object (a copy)
static cJSON* deterministic_metrics(const cJSON* metrics) {
  cJSON* c = cJSON_Duplicate(metrics, 1);
  if (c) {
    cJSON_DeleteItemFromObjectCaseSensitive(c, "us_per_frame");
    cJSON_DeleteItemFromObjectCaseSensitive(c, "frame_cost_vs_kinematics");
  }
  return c;
}

int render_replay(const ct_walkexp_def* def, const cJSON* run, const char* run_path, int nq,
                  int nframes, int quiet, render_recorder* rec, char* err, int err_sz) {
  cJSON *metrics = NULL, *diag = NULL;
  int ok = 0;
  ct_status st;

  // every frame kept
  rec->nq = nq;
  rec->cap = nframes > 0 ? nframes : 1;
  rec->qpos = (mjtNum*)malloc((size_t)rec->cap * 2 * (size_t)rec->nq * sizeof(mjtNum));
  rec->frames = (ct_walk_frame*)malloc((size_t)rec->cap * sizeof(ct_walk_frame));
  if (!rec->qpos || !rec->frames) {
    snprintf(err, (size_t)err_sz, "out of memory for %d frames", nframes);
    goto end;
  }
  if (!quiet) fprintf(stderr, "ct render: replaying %s (%d frames)\n", run_path, nframes);
  st = ct_walkexp_run(def, NULL, 1, record_frame, rec, &metrics, &diag, err, err_sz);
  if (st != CT_OK) goto end;
  if (rec->bad_nq || rec->count < 1) {
    snprintf(err, (size_t)err_sz, "%s: the replay does not match the model", run_path);
    goto end;
  }
  {
    // the replay must give the recorded metrics: else the program changed since the run
    const cJSON* recorded = cJSON_GetObjectItemCaseSensitive(run, "metrics");
    cJSON *x = deterministic_metrics(recorded), *y = deterministic_metrics(metrics);
    if (!quiet && (!x || !y || !json_close(x, y)))
      fprintf(stderr,
              "ct render: warning: the replay's metrics differ from those of %s (made by "
              "another version of ct?): the pictures show this program's run\n",
              run_path);
    cJSON_Delete(x);
    cJSON_Delete(y);
  }
  ok = 1;

end:
  cJSON_Delete(metrics);
  cJSON_Delete(diag);
  return ok;
}

void render_recorder_free(render_recorder* rec) {
  free(rec->qpos);
  free(rec->frames);
  rec->qpos = NULL;
  rec->frames = NULL;
}
