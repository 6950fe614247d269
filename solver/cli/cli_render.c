// ct render: pictures and videos of a walk run. Runs are deterministic, so the run is
// replayed from the effective config its run.json records (ct_walkexp_run with a frame
// callback that keeps the coach's and the trainee's qpos of every frame); the frames are then
// drawn with MuJoCo's renderer: the TRAINEE solid, the COACH as a translucent ghost over it,
// the floor, a side view from the walker's right. MuJoCo's mjr_ functions need a current
// OpenGL context: a hidden GLFW window under an X server (Xvfb when headless). Videos are
// encoded by ffmpeg. This is the only file of the program that needs GLFW, OpenGL and libpng;
// without them (CT_HAVE_RENDER undefined) `ct render` only says so. Usage: docs/render.md.
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"

static void usage(FILE* out) {
  fprintf(out,
          "usage: ct render RUN_DIR -o OUTDIR [--stills] [--video] [--foot] [--frames A:B]\n"
          "                 [--size WxH] [--fps N] [--keep-frames] [--quiet]\n"
          "\n"
          "Replay the walk run of RUN_DIR/run.json (from `ct run`, or a sweep's runs/<id>/;\n"
          "RUN_DIR may also be the run.json file) and draw it with MuJoCo: the trainee solid,\n"
          "the coach as a translucent ghost over it, the floor, seen from the right side.\n"
          "Without any of --stills, --video, --foot: --stills --video. Every file is written\n"
          "under a temporary name and renamed once complete; OUTDIR/render.json lists them.\n"
          "\n"
          "outputs:\n"
          "  --stills        OUTDIR/heel_strike.png and OUTDIR/toe_off.png: the first right\n"
          "                  heel strike and toe-off after 0.5 s (automaton transitions of the\n"
          "                  right leg; coach and loop modes: the coach's right lowest point\n"
          "                  crossing metrics.contact_height), close to the right foot\n"
          "  --video         every frame of [A, B) to OUTDIR/video.mp4 (H.264) and\n"
          "                  OUTDIR/video.gif (at most 25 fps, at most 640 pixels wide), the\n"
          "                  camera tracking the pelvis; needs ffmpeg\n"
          "  --foot          OUTDIR/foot_points.png: the trainee's right foot in a stance frame\n"
          "                  with its four constrained points (paper Fig. 6)\n"
          "\n"
          "options:\n"
          "  -o, --out DIR   output directory (required, created when needed)\n"
          "  --frames A:B    video frames A (included) to B (excluded); default all (A: or :B)\n"
          "  --size WxH      image size in pixels; default 1280x720\n"
          "  --fps N         video playback rate, frames per second; default the run's fps\n"
          "                  (real time); lower values give slow motion\n"
          "  --keep-frames   keep the video frames as OUTDIR/frames/%%05d.png\n"
          "  -q, --quiet     no progress or notes on stderr\n"
          "  -h, --help      this help\n"
          "\n"
          "Needs an X server (DISPLAY): headless, run `xvfb-run -a ct render ...`.\n"
          "exit status: 0 success, 1 error (run.json missing or not a walk run, no X server,\n"
          "ffmpeg missing, rendering or I/O error), 2 usage error\n");
}

#ifndef CT_HAVE_RENDER

int ct_cli_render(int argc, char** argv) {
  for (int i = 1; i < argc; i++)
    if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
      usage(stdout);
      return 0;
    }
  fprintf(stderr,
          "ct render: this ct was built without rendering support (configured with\n"
          "-DCT_RENDER=OFF, or CMake did not find GLFW 3, OpenGL and libpng: install\n"
          "libglfw3-dev libgl-dev libpng-dev, see scripts/deps, and rebuild)\n");
  return 1;
}

#else  // CT_HAVE_RENDER

#include <GLFW/glfw3.h>
#include <png.h>

#include "ct/base/ct_io.h"
#include "ct/kin/ct_model.h"
#include "ct/exp/ct_sweep.h"
#include "ct/base/ct_version.h"
#include "ct/exp/ct_walkexp.h"

#define PATH_SZ 4096
#define MAX_TMP 8

// ---------------------------------------------------------------- options
typedef struct render_opts_ {
  const char* run;        // RUN_DIR or its run.json
  const char* outdir;     // OUTDIR
  int stills, video, foot, keep_frames, quiet;
  int frame_a, frame_b;   // video range [A, B); -1 = default (0, all)
  int width, height;      // pixels
  double fps;             // video playback rate, frames/s; 0 = the run's fps
} render_opts;

// ---------------------------------------------------------------- temporary files
// everything written under a temporary name, removed on any error (also from the MuJoCo
// error handler, which must not return)
static struct {
  char file[MAX_TMP][PATH_SZ + 64];   // temporary files not yet renamed
  char frames_dir[PATH_SZ];      // temporary frames directory ("" = none)
  int frame_a, frame_b;          // frame files written in it: [a, b)
} g_tmp;

static int g_quiet = 0;
static char g_glfw_err[512];

static void tmp_add(const char* path) {
  for (int i = 0; i < MAX_TMP; i++)
    if (!g_tmp.file[i][0]) {
      snprintf(g_tmp.file[i], sizeof(g_tmp.file[i]), "%s", path);
      return;
    }
}

static void tmp_forget(const char* path) {
  for (int i = 0; i < MAX_TMP; i++)
    if (!strcmp(g_tmp.file[i], path)) g_tmp.file[i][0] = 0;
}

// remove the frame files [a, b) and the palette of a frames directory, then the directory
static void remove_frames(const char* dir, int a, int b) {
  char p[PATH_SZ + 32];
  for (int k = a; k < b; k++) {
    snprintf(p, sizeof(p), "%s/%05d.png", dir, k);
    remove(p);
  }
  snprintf(p, sizeof(p), "%s/palette.png", dir);
  remove(p);
  rmdir(dir);
}

static void tmp_cleanup(void) {
  for (int i = 0; i < MAX_TMP; i++)
    if (g_tmp.file[i][0]) {
      remove(g_tmp.file[i]);
      g_tmp.file[i][0] = 0;
    }
  if (g_tmp.frames_dir[0]) remove_frames(g_tmp.frames_dir, g_tmp.frame_a, g_tmp.frame_b);
  g_tmp.frames_dir[0] = 0;
}

static void mujoco_error(const char* msg) {
  fprintf(stderr, "ct render: MuJoCo error: %s\n", msg);
  tmp_cleanup();
  exit(1);
}

static void mujoco_warning(const char* msg) {
  if (!g_quiet) fprintf(stderr, "ct render: MuJoCo warning: %s\n", msg);
}

static void glfw_error(int code, const char* msg) {
  snprintf(g_glfw_err, sizeof(g_glfw_err), "GLFW error 0x%x: %s", code, msg);
}

// ---------------------------------------------------------------- arguments
static int usage_error(const char* msg) {
  if (msg) fprintf(stderr, "ct render: %s\n", msg);
  fprintf(stderr, "(ct render --help for the options)\n");
  return 2;
}

// a whole decimal integer in [lo, hi]; returns 1 on success
static int parse_int(const char* s, int lo, int hi, int* out) {
  char* end;
  long v;
  if (!s || !*s) return 0;
  errno = 0;
  v = strtol(s, &end, 10);
  if (errno || *end || v < lo || v > hi) return 0;
  *out = (int)v;
  return 1;
}

// "A:B", "A:" or ":B"
static int parse_range(const char* s, int* a, int* b) {
  char buf[64];
  char* colon;
  if (strlen(s) >= sizeof(buf)) return 0;
  strcpy(buf, s);
  if (!(colon = strchr(buf, ':'))) return 0;
  *colon = 0;
  *a = 0;
  *b = -1;
  if (buf[0] && !parse_int(buf, 0, 100000000, a)) return 0;
  if (colon[1] && !parse_int(colon + 1, 1, 100000000, b)) return 0;
  return *b < 0 || *b > *a;
}

// "WxH"
static int parse_size(const char* s, int* w, int* h) {
  char buf[64];
  char* x;
  if (strlen(s) >= sizeof(buf)) return 0;
  strcpy(buf, s);
  if (!(x = strchr(buf, 'x')) && !(x = strchr(buf, 'X'))) return 0;
  *x = 0;
  return parse_int(buf, 16, 8192, w) && parse_int(x + 1, 16, 8192, h);
}

// option value: "--opt V", "--opt=V"; returns NULL (and *bad = 1 when the value is missing)
static const char* opt_value(int argc, char** argv, int* i, const char* name, int* bad) {
  size_t n = strlen(name);
  const char* a = argv[*i];
  if (!strcmp(a, name)) {
    if (*i + 1 >= argc) {
      *bad = 1;
      return NULL;
    }
    return argv[++*i];
  }
  if (!strncmp(a, name, n) && a[n] == '=') return a + n + 1;
  return NULL;
}

// returns -1 to go on, else the exit status
static int parse_args(int argc, char** argv, render_opts* o) {
  memset(o, 0, sizeof(*o));
  o->frame_a = o->frame_b = -1;
  o->width = 1280;
  o->height = 720;
  for (int i = 1; i < argc; i++) {
    const char* a = argv[i];
    const char* v;
    int bad = 0;
    char msg[256];
    if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
      usage(stdout);
      return 0;
    } else if (!strcmp(a, "--stills")) {
      o->stills = 1;
    } else if (!strcmp(a, "--video")) {
      o->video = 1;
    } else if (!strcmp(a, "--foot")) {
      o->foot = 1;
    } else if (!strcmp(a, "--keep-frames")) {
      o->keep_frames = 1;
    } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
      o->quiet = 1;
    } else if (!strcmp(a, "-o") || !strcmp(a, "--out")) {
      if (i + 1 >= argc) return usage_error("-o needs a directory");
      o->outdir = argv[++i];
    } else if (!strncmp(a, "--out=", 6)) {
      o->outdir = a + 6;
    } else if (!strncmp(a, "-o", 2) && a[2]) {
      o->outdir = a + 2;
    } else if ((v = opt_value(argc, argv, &i, "--frames", &bad)) || bad) {
      if (bad || !parse_range(v, &o->frame_a, &o->frame_b)) {
        snprintf(msg, sizeof(msg), "--frames needs A:B with 0 <= A < B (got '%s')", v ? v : "");
        return usage_error(msg);
      }
    } else if ((v = opt_value(argc, argv, &i, "--size", &bad)) || bad) {
      if (bad || !parse_size(v, &o->width, &o->height)) {
        snprintf(msg, sizeof(msg), "--size needs WxH, each in [16, 8192] (got '%s')", v ? v : "");
        return usage_error(msg);
      }
    } else if ((v = opt_value(argc, argv, &i, "--fps", &bad)) || bad) {
      char* end = NULL;
      if (!bad) o->fps = strtod(v, &end);
      if (bad || !end || *end || !(o->fps > 0 && o->fps <= 1000)) {
        snprintf(msg, sizeof(msg), "--fps needs a number in (0, 1000] (got '%s')", v ? v : "");
        return usage_error(msg);
      }
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "ct render: unknown option '%s'\n", a);
      return usage_error(NULL);
    } else if (o->run) {
      fprintf(stderr, "ct render: more than one RUN_DIR ('%s', '%s')\n", o->run, a);
      return usage_error(NULL);
    } else {
      o->run = a;
    }
  }
  if (!o->run) return usage_error("no RUN_DIR given");
  if (!o->outdir || !o->outdir[0]) return usage_error("no output directory (-o OUTDIR)");
  if (!o->stills && !o->video && !o->foot) o->stills = o->video = 1;
  return -1;
}

// ---------------------------------------------------------------- the run
// the effective config of run.json as a walk definition; 0 with a message naming the file
static int read_run(const char* path, ct_walkexp_def* def, cJSON** run_out, char* err,
                    int err_sz) {
  cJSON* run = ct_json_load(path, NULL, err, err_sz);
  const cJSON *exp, *config;
  ct_cfg c;
  ct_cfg_obj root;
  char src[PATH_SZ + 16];
  if (!run) return 0;
  exp = cJSON_GetObjectItemCaseSensitive(run, "experiment");
  config = cJSON_GetObjectItemCaseSensitive(run, "config");
  if (!cJSON_IsObject(run) || !cJSON_IsString(exp) || !cJSON_IsObject(config)) {
    snprintf(err, (size_t)err_sz, "%s: not a run result (no \"experiment\" and \"config\")",
             path);
    cJSON_Delete(run);
    return 0;
  }
  if (strcmp(exp->valuestring, "walk") != 0) {
    snprintf(err, (size_t)err_sz, "%s: not a walk run (experiment '%s'): nothing to render",
             path, exp->valuestring);
    cJSON_Delete(run);
    return 0;
  }
  snprintf(src, sizeof(src), "%s (config)", path);
  *def = ct_default_walkexp_def();
  ct_cfg_begin(&c, src, err, err_sz);
  if (ct_cfg_root(&c, config, &root)) {
    ct_cfg_accept(&root, "experiment");
    ct_walkexp_read(&c, &root, def);
    ct_cfg_finish(&c, &root);
  }
  if (c.failed) {
    cJSON_Delete(run);
    return 0;
  }
  def->trajectory = 0;
  *run_out = run;
  return 1;
}

// every frame of the replay: both qpos and the validated frame
typedef struct recorder_ {
  int nq, cap, count;
  mjtNum* qpos;             // (cap x 2 x nq): [frame][CT_BODY_*][nq]
  ct_walk_frame* frames;    // (cap)
  int bad_nq;               // the replayed model's nq differs from ours
} recorder;

static void record_frame(void* user, const mjModel* m, const mjData* coach,
                         const mjData* trainee, const ct_walk_frame* frame) {
  recorder* rec = (recorder*)user;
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

// ---------------------------------------------------------------- choosing the frames
// A heel strike must start a contact, a toe-off end one, that lasts at least MIN_CONTACT_S:
// a longer (caricatured) leg may brush the floor with its toe in mid-swing for a few frames,
// which is a contact event but neither a heel strike nor a toe-off.
#define MIN_CONTACT_S 0.1

typedef struct still_pick_ {
  int frame;               // frame index
  const char* event;       // how it was found
  int after_min;           // 1: found at t >= t_min as asked
  int lasting;             // 1: the contact lasts MIN_CONTACT_S
} still_pick;

enum { EV_HEEL_STRIKE = 0, EV_TOE_OFF = 1 };

// the lowest of the right foot's four points of one structure, m
static double right_lowest(const ct_walk_frame* fr, int body) {
  double z = fr->pz[body][0][0];
  for (int p = 1; p < 4; p++)
    if (fr->pz[body][0][p] < z) z = fr->pz[body][0][p];
  return z;
}

// the right foot in contact in frame k: its automaton is INVERSE (automaton != 0), or the
// coach's lowest right point is at most h above the floor
static int in_contact(const recorder* rec, int k, int automaton, double h) {
  if (automaton) return rec->frames[k].state[0] == CT_LEG_INVERSE;
  return right_lowest(&rec->frames[k], CT_BODY_COACH) <= h;
}

// first frame k at t >= t_min where the contact starts (heel strike) or ends (toe-off);
// the contact must cover n frames from k on (heel strike) or before k (toe-off); -1 if none
static int contact_event(const recorder* rec, int kind, int automaton, double h,
                         double t_min, int n) {
  for (int k = 1; k < rec->count; k++) {
    int before = in_contact(rec, k - 1, automaton, h), now = in_contact(rec, k, automaton, h);
    int lasts = 1;
    if (rec->frames[k].t < t_min) continue;
    if (kind == EV_HEEL_STRIKE && !(!before && now)) continue;
    if (kind == EV_TOE_OFF && !(before && !now)) continue;
    for (int j = 1; j < n && lasts; j++) {
      int i = kind == EV_HEEL_STRIKE ? k + j : k - 1 - j;
      if (i >= 0 && i < rec->count) lasts = in_contact(rec, i, automaton, h);
    }
    if (lasts) return k;
  }
  return -1;
}

// the still of an event: the mode's own events (automaton, else the coach's lowest point),
// then the other kind; first at t >= t_min with a lasting contact, then at any time, then
// with any contact; at worst the middle frame
static still_pick pick_event(const recorder* rec, int kind, int automaton, double t_min,
                             double h, double fps) {
  static const char* const auto_name[2] = {"right leg automaton DIRECT -> INVERSE",
                                           "right leg automaton INVERSE -> DIRECT"};
  static const char* const low_name[2] = {
      "coach's right lowest point goes below metrics.contact_height",
      "coach's right lowest point goes above metrics.contact_height"};
  int n = (int)ceil(MIN_CONTACT_S * fps - 1e-9);
  still_pick p;
  if (n < 1) n = 1;
  for (int pass = 0; pass < 4; pass++) {
    double tm = pass % 2 == 0 ? t_min : -1.0;
    int nn = pass < 2 ? n : 1;
    p.after_min = pass % 2 == 0;
    p.lasting = pass < 2;
    if (automaton && (p.frame = contact_event(rec, kind, 1, h, tm, nn)) >= 0) {
      p.event = auto_name[kind];
      return p;
    }
    if ((p.frame = contact_event(rec, kind, 0, h, tm, nn)) >= 0) {
      p.event = low_name[kind];
      return p;
    }
  }
  p.frame = rec->count / 2;
  p.event = "no event in the run: its middle frame";
  p.after_min = p.lasting = 0;
  return p;
}

// the stance frame of the foot picture: the right foot of the trainee touching the floor
// (lowest point at most h high) and flattest on it (smallest highest point of the four),
// after t_min; relaxed to any time, then to any height when no frame qualifies
static int pick_stance(const recorder* rec, double t_min, double h) {
  int best = -1;
  double best_z = 0;
  for (int pass = 0; pass < 3 && best < 0; pass++)
    for (int k = 0; k < rec->count; k++) {
      const ct_walk_frame* fr = &rec->frames[k];
      double z = -1e300;
      if (pass == 0 && fr->t < t_min) continue;
      if (pass < 2 && right_lowest(fr, CT_BODY_TRAINEE) > h) continue;
      for (int p = 0; p < 4; p++)
        if (fr->pz[CT_BODY_TRAINEE][0][p] > z) z = fr->pz[CT_BODY_TRAINEE][0][p];
      if (best < 0 || z < best_z) {
        best = k;
        best_z = z;
      }
    }
  return best < 0 ? 0 : best;
}

// ---------------------------------------------------------------- the renderer
typedef struct renderer_ {
  mjModel* m;
  mjData *dt, *dc;          // trainee, coach
  ct_walker_map map;
  GLFWwindow* win;
  mjvScene scn;
  mjvOption opt;
  mjvCamera cam;
  mjrContext con;
  int w, h;                 // pixels
  unsigned char* rgb;       // (w x h x 3), bottom row first
  int have_scene, have_con;
} renderer;

enum { VIEW_TRACK = 0, VIEW_FOOT_SIDE = 1, VIEW_FOOT_CLOSE = 2 };

static const float ghost_rgba[4] = {0.6f, 0.85f, 1.0f, 0.25f};   // drawn twice: ~0.45
static const float ghost_emission = 0.5f;
static const float point_rgba[4][4] = {
    {0.90f, 0.10f, 0.10f, 1}, {1.00f, 0.60f, 0.00f, 1},
    {0.10f, 0.65f, 0.15f, 1}, {0.15f, 0.30f, 0.95f, 1}};

static void renderer_free(renderer* r) {
  if (r->have_con) mjr_freeContext(&r->con);
  if (r->have_scene) mjv_freeScene(&r->scn);
  if (r->win) glfwDestroyWindow(r->win);
  // no glfwTerminate: it closes the display and unloads Mesa's driver, whose teardown
  // leaks a few bytes that LeakSanitizer reports from an unloaded (unsuppressible) module;
  // the process ends right after this command anyway
  free(r->rgb);
  if (r->dt) mj_deleteData(r->dt);
  if (r->dc) mj_deleteData(r->dc);
  if (r->m) mj_deleteModel(r->m);
  memset(r, 0, sizeof(*r));
}

// the model (the same one the run builds), the GL context and the offscreen buffer
static int renderer_init(renderer* r, const ct_walkexp_def* def, int w, int h, int quiet,
                         char* err, int err_sz) {
  GLint max_rb = 0, max_vp[2] = {0, 0};
  int fontscale;
  memset(r, 0, sizeof(*r));
  r->m = def->model[0] ? ct_model_from_file(def->model, err, err_sz)
                       : ct_walker_load(&def->walker, err, err_sz);
  if (!r->m) return 0;
  if (ct_walker_map_init(&r->map, r->m, err, err_sz) != CT_OK) return 0;
  r->dt = mj_makeData(r->m);
  r->dc = mj_makeData(r->m);
  if (!r->dt || !r->dc) {
    snprintf(err, (size_t)err_sz, "cannot allocate mjData");
    return 0;
  }

  // a hidden window: only its OpenGL context is used
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    snprintf(err, (size_t)err_sz,
             "cannot open the X display '%s' (%s); headless, run under xvfb-run -a",
             getenv("DISPLAY"), g_glfw_err[0] ? g_glfw_err : "glfwInit failed");
    return 0;
  }
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_FALSE);
  if (!(r->win = glfwCreateWindow(64, 64, "ct render", NULL, NULL))) {
    snprintf(err, (size_t)err_sz, "cannot create an OpenGL context on '%s' (%s)",
             getenv("DISPLAY"), g_glfw_err[0] ? g_glfw_err : "glfwCreateWindow failed");
    glfwTerminate();
    return 0;
  }
  glfwMakeContextCurrent(r->win);

  // the offscreen buffer: the requested size, within what OpenGL allows
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_vp);
  {
    int lw = max_rb > 0 ? max_rb : w, lh = max_rb > 0 ? max_rb : h;
    if (max_vp[0] > 0 && max_vp[0] < lw) lw = max_vp[0];
    if (max_vp[1] > 0 && max_vp[1] < lh) lh = max_vp[1];
    if (w > lw || h > lh) {
      int nw = w > lw ? lw : w, nh = h > lh ? lh : h;
      fprintf(stderr, "ct render: --size %dx%d exceeds the OpenGL limit %dx%d: clamped to %dx%d\n",
              w, h, lw, lh, nw, nh);
      w = nw;
      h = nh;
    }
  }
  // a 2048 shadow map looks the same as the default 4096 at these sizes, at a quarter of its
  // memory and set-up time in software rendering
  if ((w > h ? w : h) <= 1600 && r->m->vis.quality.shadowsize > 2048)
    r->m->vis.quality.shadowsize = 2048;
  r->m->vis.global.offwidth = w;
  r->m->vis.global.offheight = h;
  fontscale = h <= 400 ? mjFONTSCALE_100 : h <= 800 ? mjFONTSCALE_150 : mjFONTSCALE_200;

  mjv_defaultOption(&r->opt);
  mjv_defaultCamera(&r->cam);
  mjv_defaultScene(&r->scn);
  mjr_defaultContext(&r->con);
  mjv_makeScene(r->m, &r->scn, 2000);
  r->have_scene = 1;
  mjr_makeContext(r->m, &r->con, fontscale);
  r->have_con = 1;
  mjr_setBuffer(mjFB_OFFSCREEN, &r->con);
  if (r->con.currentBuffer != mjFB_OFFSCREEN) {
    snprintf(err, (size_t)err_sz, "the OpenGL context has no offscreen framebuffer");
    return 0;
  }
  if (r->con.offWidth < w || r->con.offHeight < h) {
    int nw = r->con.offWidth < w ? r->con.offWidth : w;
    int nh = r->con.offHeight < h ? r->con.offHeight : h;
    fprintf(stderr, "ct render: the offscreen buffer is %dx%d: images clamped to %dx%d\n",
            r->con.offWidth, r->con.offHeight, nw, nh);
    w = nw;
    h = nh;
  }
  r->w = w;
  r->h = h;
  if (!(r->rgb = (unsigned char*)malloc((size_t)w * (size_t)h * 3))) {
    snprintf(err, (size_t)err_sz, "out of memory for a %dx%d image", w, h);
    return 0;
  }

  // the model's own sites are hidden: the points are drawn on purpose where they matter
  for (int g = 0; g < mjNGROUP; g++) r->opt.sitegroup[g] = 0;
  if (!quiet && r->m->geom_matid[r->map.floor_geom] < 0)
    fprintf(stderr, "ct render: note: the floor has no material: drawn in a flat colour\n");
  return 1;
}

// the coach and the trainee of frame k, forward kinematics done
static void load_frame(renderer* r, const recorder* rec, int k) {
  const mjtNum* q = rec->qpos + (size_t)k * 2 * (size_t)rec->nq;
  mju_copy(r->dt->qpos, q + CT_BODY_TRAINEE * rec->nq, rec->nq);
  mju_copy(r->dc->qpos, q + CT_BODY_COACH * rec->nq, rec->nq);
  mj_fwdPosition(r->m, r->dt);
  mj_fwdPosition(r->m, r->dc);
}

// centre of the trainee's four right points
static void right_points_centre(const renderer* r, double c[3]) {
  c[0] = c[1] = c[2] = 0;
  for (int p = 0; p < 4; p++)
    for (int i = 0; i < 3; i++) c[i] += 0.25 * r->dt->site_xpos[3 * r->map.site[0][p] + i];
}

// one more decor geom in the scene (NULL when the scene is full)
static mjvGeom* add_geom(mjvScene* scn) {
  mjvGeom* g;
  if (scn->ngeom >= scn->maxgeom) return NULL;
  g = scn->geoms + scn->ngeom++;
  return g;
}

// the four points of the trainee's right foot, big and coloured, with their names
static void add_points(renderer* r) {
  static const double lift[4] = {0.055, 0.115, 0.085, 0.055};   // label heights, m
  static const double ahead[4] = {-0.03, -0.01, 0.01, 0.03};    // label x offsets, m
  for (int p = 0; p < 4; p++) {
    const mjtNum* x = r->dt->site_xpos + 3 * r->map.site[0][p];
    mjtNum size[3] = {0.011, 0.011, 0.011};
    mjtNum top[3] = {x[0] + ahead[p], x[1] - 0.06, x[2] + lift[p]};
    mjvGeom* g;
    if ((g = add_geom(&r->scn))) {
      mjv_initGeom(g, mjGEOM_SPHERE, size, x, NULL, point_rgba[p]);
      g->category = mjCAT_DECOR;
      g->emission = 0.4f;
    }
    if ((g = add_geom(&r->scn))) {   // a leader line from the point to its label
      mjv_initGeom(g, mjGEOM_LINE, NULL, NULL, NULL, point_rgba[p]);
      g->category = mjCAT_DECOR;
      mjv_makeConnector(g, mjGEOM_LINE, 3, x[0], x[1], x[2], top[0], top[1], top[2]);
    }
    if ((g = add_geom(&r->scn))) {   // an invisible anchor carrying the label
      float clear[4] = {0, 0, 0, 0};
      mjtNum s[3] = {0.001, 0.001, 0.001};
      mjv_initGeom(g, mjGEOM_SPHERE, s, top, NULL, clear);
      g->category = mjCAT_DECOR;
      snprintf(g->label, sizeof(g->label), "%s", ct_walker_point_name(p));
    }
  }
}

// the scene of the loaded frame from one view; ghost: add the coach
static void build_scene(renderer* r, int view, int ghost) {
  int n0;
  r->cam.azimuth = 90;   // looking along +y: the walker's right side, walking to the right
  if (view == VIEW_TRACK) {
    // tracking the pelvis subtree; lookat preset on it so that no filter lag remains
    r->cam.type = mjCAMERA_TRACKING;
    r->cam.trackbodyid = r->map.pelvis_body;
    mju_copy3(r->cam.lookat, r->dt->subtree_com + 3 * r->map.pelvis_body);
    r->cam.distance = 2.9;
    r->cam.elevation = -6;
  } else {
    double c[3];
    right_points_centre(r, c);
    r->cam.type = mjCAMERA_FREE;
    if (view == VIEW_FOOT_SIDE) {
      r->cam.lookat[0] = c[0];
      r->cam.lookat[1] = r->dt->xpos[3 * r->map.pelvis_body + 1];
      r->cam.lookat[2] = 0.35;
      r->cam.distance = 1.5;
      r->cam.elevation = -10;
    } else {
      r->cam.lookat[0] = c[0] + 0.02;
      r->cam.lookat[1] = c[1];
      r->cam.lookat[2] = c[2] + 0.05;
      r->cam.distance = 0.5;
      r->cam.elevation = -14;
    }
  }
  mjv_updateScene(r->m, r->dt, &r->opt, NULL, &r->cam, mjCAT_ALL, &r->scn);
  if (ghost) {
    // the coach: its bodies' geoms only, light and translucent
    n0 = r->scn.ngeom;
    mjv_addGeoms(r->m, r->dc, &r->opt, NULL, mjCAT_DYNAMIC, &r->scn);
    for (int i = n0; i < r->scn.ngeom; i++) {
      memcpy(r->scn.geoms[i].rgba, ghost_rgba, sizeof(ghost_rgba));
      r->scn.geoms[i].emission = ghost_emission;
    }
  }
  if (view == VIEW_FOOT_CLOSE) {
    // see through the right foot and toes to the points on the sole
    for (int i = 0; i < r->scn.ngeom; i++) {
      mjvGeom* g = r->scn.geoms + i;
      if (g->objtype == mjOBJ_GEOM &&
          (g->objid == r->map.foot_geom[0] || g->objid == r->map.toes_geom[0]))
        g->rgba[3] = 0.25f;
    }
    add_points(r);
  }
}

// render the scene with a caption (two columns, may be NULL) into r->rgb
static void draw(renderer* r, const char* left, const char* right) {
  mjrRect vp = {0, 0, r->w, r->h};
  mjr_render(vp, &r->scn, &r->con);
  if (left) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, vp, left, right, &r->con);
  mjr_readPixels(r->rgb, NULL, vp, &r->con);
}

// write r->rgb (bottom row first) as a PNG; fast: favour speed over size (video frames)
static int write_png(const renderer* r, const char* path, int fast, char* err, int err_sz) {
  png_image img;
  memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  img.width = (png_uint_32)r->w;
  img.height = (png_uint_32)r->h;
  img.format = PNG_FORMAT_RGB;
  img.flags = fast ? PNG_IMAGE_FLAG_FAST : 0;
  if (!png_image_write_to_file(&img, path, 0, r->rgb, -(png_int_32)(3 * r->w), NULL)) {
    snprintf(err, (size_t)err_sz, "%s: cannot write the PNG (%s)", path, img.message);
    png_image_free(&img);
    return 0;
  }
  return 1;
}

// render the loaded frame to OUTDIR/name through a temporary file
static int write_image(renderer* r, const char* outdir, const char* name, const char* left,
                       const char* right, char* err, int err_sz) {
  char path[PATH_SZ], tmp[PATH_SZ + 32];
  if (snprintf(path, sizeof(path), "%s/%s", outdir, name) >= (int)sizeof(path)) {
    snprintf(err, (size_t)err_sz, "%s: output directory name too long", outdir);
    return 0;
  }
  snprintf(tmp, sizeof(tmp), "%s.tmp.%ld", path, (long)getpid());
  draw(r, left, right);
  tmp_add(tmp);
  if (!write_png(r, tmp, 0, err, err_sz)) return 0;
  if (rename(tmp, path) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot write (%s)", path, strerror(errno));
    return 0;
  }
  tmp_forget(tmp);
  return 1;
}

// ---------------------------------------------------------------- ffmpeg
// an executable named prog on PATH
static int find_program(const char* prog) {
  const char* path = getenv("PATH");
  char dir[PATH_SZ], file[PATH_SZ + 64];
  while (path && *path) {
    size_t n = strcspn(path, ":");
    if (n > 0 && n < sizeof(dir)) {
      memcpy(dir, path, n);
      dir[n] = 0;
      snprintf(file, sizeof(file), "%s/%s", dir, prog);
      if (access(file, X_OK) == 0) return 1;
    }
    path += n;
    if (*path == ':') path++;
  }
  return 0;
}

// run argv (argv[0] looked up on PATH); 1 when it exits with 0
static int run_program(char* const argv[], char* err, int err_sz) {
  pid_t pid;
  int status = 0;
  fflush(stdout);
  fflush(stderr);
  if ((pid = fork()) < 0) {
    snprintf(err, (size_t)err_sz, "cannot start %s (%s)", argv[0], strerror(errno));
    return 0;
  }
  if (pid == 0) {
    execvp(argv[0], argv);
    _exit(127);
  }
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      snprintf(err, (size_t)err_sz, "%s: wait failed (%s)", argv[0], strerror(errno));
      return 0;
    }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    snprintf(err, (size_t)err_sz, "%s failed (exit status %d; its messages are above)",
             argv[0], WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    return 0;
  }
  return 1;
}

// encode frames_dir/%05d.png (from frame a) into OUTDIR/video.mp4 and OUTDIR/video.gif
static int encode_video(const char* frames_dir, int a, double fps, double gif_fps, int w,
                        const char* outdir, char* err, int err_sz) {
  char in[PATH_SZ + 32], start[32], rate[32], palette[PATH_SZ + 32], vf[256];
  char mp4[PATH_SZ], mp4_tmp[PATH_SZ + 32], gif[PATH_SZ], gif_tmp[PATH_SZ + 32];
  snprintf(in, sizeof(in), "%s/%%05d.png", frames_dir);
  snprintf(palette, sizeof(palette), "%s/palette.png", frames_dir);
  snprintf(start, sizeof(start), "%d", a);
  snprintf(rate, sizeof(rate), "%.9g", fps);
  snprintf(mp4, sizeof(mp4), "%s/video.mp4", outdir);
  snprintf(gif, sizeof(gif), "%s/video.gif", outdir);
  snprintf(mp4_tmp, sizeof(mp4_tmp), "%s.tmp.%ld", mp4, (long)getpid());
  snprintf(gif_tmp, sizeof(gif_tmp), "%s.tmp.%ld", gif, (long)getpid());

  // H.264 needs an even size for yuv420p: crop the odd last column or row
  {
    char* argv[] = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", rate,
                    "-start_number", start, "-i", in, "-vf",
                    "crop=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-preset",
                    "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-threads", "2",
                    "-movflags", "+faststart", "-f", "mp4", mp4_tmp, NULL};
    tmp_add(mp4_tmp);
    if (!run_program(argv, err, err_sz)) return 0;
  }

  // GIF: fewer frames per second (same playback speed), at most 640 pixels wide, one palette
  // for the whole clip (two passes)
  snprintf(vf, sizeof(vf), "fps=%.9g,scale=%d:-1:flags=lanczos", gif_fps, w < 640 ? w : 640);
  {
    char pvf[300];
    char* argv[] = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", rate,
                    "-start_number", start, "-i", in, "-vf", pvf, "-frames:v", "1",
                    "-update", "1", palette, NULL};
    snprintf(pvf, sizeof(pvf), "%s,palettegen", vf);
    if (!run_program(argv, err, err_sz)) return 0;
  }
  {
    char lavfi[320];
    char* argv[] = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", rate,
                    "-start_number", start, "-i", in, "-i", palette, "-lavfi", lavfi,
                    "-threads", "2", "-f", "gif", gif_tmp, NULL};
    snprintf(lavfi, sizeof(lavfi), "%s[x];[x][1:v]paletteuse", vf);
    tmp_add(gif_tmp);
    if (!run_program(argv, err, err_sz)) return 0;
  }
  if (rename(mp4_tmp, mp4) != 0 || rename(gif_tmp, gif) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot write the video (%s)", outdir, strerror(errno));
    return 0;
  }
  tmp_forget(mp4_tmp);
  tmp_forget(gif_tmp);
  return 1;
}

// ---------------------------------------------------------------- the command
static void add_frame_info(cJSON* o, const char* file, int k, double t) {
  cJSON_AddStringToObject(o, "file", file);
  cJSON_AddNumberToObject(o, "frame", k);
  cJSON_AddNumberToObject(o, "t", t);
}

static int render_all(const render_opts* o, const char* run_path, ct_walkexp_def* def,
                      const cJSON* run, char* err, int err_sz) {
  renderer r;
  recorder rec;
  cJSON *metrics = NULL, *diag = NULL, *out = NULL, *files;
  int ok = 0, nframes = (int)llround(def->duration * def->fps);
  int a = 0, b = nframes, automaton;
  const char* mode = ct_walk_mode_names[def->walk.mode];
  double fps = o->fps > 0 ? o->fps : def->fps;
  double t_min = 0.5, h = def->metrics.contact_height;
  char left[256], right[512];
  ct_status st;

  memset(&rec, 0, sizeof(rec));
  if (!renderer_init(&r, def, o->width, o->height, o->quiet, err, err_sz)) goto end;

  // replay the run, keeping every frame
  rec.nq = r.m->nq;
  rec.cap = nframes > 0 ? nframes : 1;
  rec.qpos = (mjtNum*)malloc((size_t)rec.cap * 2 * (size_t)rec.nq * sizeof(mjtNum));
  rec.frames = (ct_walk_frame*)malloc((size_t)rec.cap * sizeof(ct_walk_frame));
  if (!rec.qpos || !rec.frames) {
    snprintf(err, (size_t)err_sz, "out of memory for %d frames", nframes);
    goto end;
  }
  if (!o->quiet) fprintf(stderr, "ct render: replaying %s (%d frames)\n", run_path, nframes);
  st = ct_walkexp_run(def, NULL, 1, record_frame, &rec, &metrics, &diag, err, err_sz);
  if (st != CT_OK) goto end;
  if (rec.bad_nq || rec.count < 1) {
    snprintf(err, (size_t)err_sz, "%s: the replay does not match the model", run_path);
    goto end;
  }
  {
    // the replay must give the recorded metrics: else the program changed since the run
    const cJSON* recorded = cJSON_GetObjectItemCaseSensitive(run, "metrics");
    cJSON *x = deterministic_metrics(recorded), *y = deterministic_metrics(metrics);
    if (!o->quiet && (!x || !y || !json_close(x, y)))
      fprintf(stderr,
              "ct render: warning: the replay's metrics differ from those of %s (made by "
              "another version of ct?): the pictures show this program's run\n",
              run_path);
    cJSON_Delete(x);
    cJSON_Delete(y);
  }

  // the video range
  if (o->frame_a >= 0) a = o->frame_a;
  if (o->frame_b >= 0) b = o->frame_b;
  if (o->video && a >= rec.count) {
    snprintf(err, (size_t)err_sz, "--frames %d:%d: the run has %d frames (0 to %d)", a, b,
             rec.count, rec.count - 1);
    goto end;
  }
  if (b > rec.count) {
    if (o->video && !o->quiet)
      fprintf(stderr, "ct render: --frames: the run has %d frames: video frames %d to %d\n",
              rec.count, a, rec.count - 1);
    b = rec.count;
  }

  if ((st = ct_mkdir_p(o->outdir, err, err_sz)) != CT_OK) goto end;
  out = cJSON_CreateObject();
  cJSON_AddStringToObject(out, "run", run_path);
  cJSON_AddStringToObject(out, "version", CT_VERSION_STRING);
  cJSON_AddStringToObject(out, "mode", mode);
  cJSON_AddNumberToObject(out, "width", r.w);
  cJSON_AddNumberToObject(out, "height", r.h);
  cJSON_AddNumberToObject(out, "run_fps", def->fps);
  cJSON_AddNumberToObject(out, "run_frames", rec.count);
  files = cJSON_AddArrayToObject(out, "files");

  // the video: every frame of [a, b), tracking the pelvis
  if (o->video) {
    char dir[PATH_SZ], kept[PATH_SZ];
    double gif_fps = fps < 25 ? fps : 25;
    cJSON* v = cJSON_AddObjectToObject(out, "video");
    snprintf(kept, sizeof(kept), "%s/frames", o->outdir);
    if (snprintf(dir, sizeof(dir), "%s/frames.tmp.%ld", o->outdir, (long)getpid()) >=
        (int)sizeof(dir) - 16) {
      snprintf(err, (size_t)err_sz, "%s: output directory name too long", o->outdir);
      goto end;
    }
    if (mkdir(dir, 0777) != 0) {
      snprintf(err, (size_t)err_sz, "%s: cannot create (%s)", dir, strerror(errno));
      goto end;
    }
    snprintf(g_tmp.frames_dir, PATH_SZ, "%s", dir);
    g_tmp.frame_a = g_tmp.frame_b = a;
    if (!o->quiet && !isatty(2))
      fprintf(stderr, "ct render: video: %d frames of %dx%d\n", b - a, r.w, r.h);
    for (int k = a; k < b; k++) {
      char file[PATH_SZ + 32];
      load_frame(&r, &rec, k);
      build_scene(&r, VIEW_TRACK, 1);
      snprintf(left, sizeof(left), "t\nmode\n");
      snprintf(right, sizeof(right), "%.2f s\n%s\ntrainee solid, coach ghost",
               rec.frames[k].t, mode);
      draw(&r, left, right);
      snprintf(file, sizeof(file), "%s/%05d.png", dir, k);
      g_tmp.frame_b = k + 1;
      if (!write_png(&r, file, 1, err, err_sz)) goto end;
      if (!o->quiet && isatty(2) && ((k - a) % 20 == 0 || k == b - 1))
        fprintf(stderr, "\rct render: frame %d/%d", k - a + 1, b - a);
    }
    if (!o->quiet && isatty(2)) fprintf(stderr, "\n");
    if (!encode_video(dir, a, fps, gif_fps, r.w, o->outdir, err, err_sz)) goto end;
    cJSON_AddItemToArray(files, cJSON_CreateString("video.mp4"));
    cJSON_AddItemToArray(files, cJSON_CreateString("video.gif"));
    cJSON_AddStringToObject(v, "file", "video.mp4");
    cJSON_AddStringToObject(v, "gif", "video.gif");
    cJSON_AddNumberToObject(v, "frame_begin", a);
    cJSON_AddNumberToObject(v, "frame_end", b);
    cJSON_AddNumberToObject(v, "t_begin", rec.frames[a].t);
    cJSON_AddNumberToObject(v, "t_end", rec.frames[b - 1].t);
    cJSON_AddNumberToObject(v, "fps", fps);
    cJSON_AddNumberToObject(v, "gif_fps", gif_fps);
    if (o->keep_frames) {
      // replace the frames of an earlier render
      struct stat sb;
      if (stat(kept, &sb) == 0) remove_frames(kept, 0, rec.count > b ? rec.count : b);
      {
        char pal[PATH_SZ + 32];
        snprintf(pal, sizeof(pal), "%s/palette.png", dir);
        remove(pal);
      }
      if (rename(dir, kept) != 0) {
        snprintf(err, (size_t)err_sz, "%s: cannot keep the frames (%s; is it a non-empty "
                 "folder of other files?)", kept, strerror(errno));
        goto end;
      }
      g_tmp.frames_dir[0] = 0;
      cJSON_AddStringToObject(v, "frames_dir", "frames");
    } else {
      remove_frames(dir, a, b);
      g_tmp.frames_dir[0] = 0;
      cJSON_AddNullToObject(v, "frames_dir");
    }
  }

  // the stills: the first right heel strike and toe-off after t_min
  automaton = def->walk.mode != CT_WALK_COACH && def->walk.mode != CT_WALK_LOOP;
  if (o->stills) {
    static const char* const names[2] = {"heel_strike", "toe_off"};
    static const char* const titles[2] = {"right heel strike", "right toe-off"};
    for (int kind = 0; kind < 2; kind++) {
      still_pick p = pick_event(&rec, kind, automaton, t_min, h, def->fps);
      char file[64];
      cJSON* s = cJSON_AddObjectToObject(out, names[kind]);
      snprintf(file, sizeof(file), "%s.png", names[kind]);
      if (!o->quiet && (!p.after_min || !p.lasting))
        fprintf(stderr, "ct render: note: no %s %s %.1f s in the run: %s (frame %d)\n",
                titles[kind], p.lasting ? "after" : "with a lasting contact after", t_min,
                p.event, p.frame);
      load_frame(&r, &rec, p.frame);
      build_scene(&r, VIEW_FOOT_SIDE, 1);
      snprintf(left, sizeof(left), "%s\nt\nmode\n", titles[kind]);
      snprintf(right, sizeof(right), "frame %d\n%.2f s\n%s\ntrainee solid, coach ghost",
               p.frame, rec.frames[p.frame].t, mode);
      if (!write_image(&r, o->outdir, file, left, right, err, err_sz)) goto end;
      cJSON_AddItemToArray(files, cJSON_CreateString(file));
      add_frame_info(s, file, p.frame, rec.frames[p.frame].t);
      cJSON_AddStringToObject(s, "event", p.event);
      cJSON_AddNumberToObject(s, "t_min", t_min);
      cJSON_AddBoolToObject(s, "after_t_min", p.after_min);
      cJSON_AddNumberToObject(s, "min_contact_s", MIN_CONTACT_S);
      cJSON_AddBoolToObject(s, "lasting_contact", p.lasting);
    }
  }

  // the foot: the four points of a stance frame
  if (o->foot) {
    int k = pick_stance(&rec, t_min, h);
    cJSON *s = cJSON_AddObjectToObject(out, "foot_points"), *pts;
    load_frame(&r, &rec, k);
    build_scene(&r, VIEW_FOOT_CLOSE, 0);
    snprintf(left, sizeof(left), "right foot\nt\n");
    snprintf(right, sizeof(right), "the four points of the floor constraint (Fig. 6)\n"
             "%.2f s (frame %d)\n", rec.frames[k].t, k);
    if (!write_image(&r, o->outdir, "foot_points.png", left, right, err, err_sz)) goto end;
    cJSON_AddItemToArray(files, cJSON_CreateString("foot_points.png"));
    add_frame_info(s, "foot_points.png", k, rec.frames[k].t);
    pts = cJSON_AddObjectToObject(s, "points_m");
    for (int p = 0; p < 4; p++) {
      const mjtNum* x = r.dt->site_xpos + 3 * r.map.site[0][p];
      double xyz[3] = {x[0], x[1], x[2]};
      cJSON_AddItemToObject(pts, ct_walker_point_name(p), cJSON_CreateDoubleArray(xyz, 3));
    }
  }

  // what was written
  {
    char path[PATH_SZ + 16];
    char* text = cJSON_Print(out);
    snprintf(path, sizeof(path), "%s/render.json", o->outdir);
    if (!text) {
      snprintf(err, (size_t)err_sz, "%s: cannot format", path);
      goto end;
    }
    st = ct_write_atomic(path, text, strlen(text), err, err_sz);
    cJSON_free(text);
    if (st != CT_OK) goto end;
    if (!o->quiet) fprintf(stderr, "ct render: wrote %s\n", path);
  }
  ok = 1;

end:
  cJSON_Delete(out);
  cJSON_Delete(metrics);
  cJSON_Delete(diag);
  free(rec.qpos);
  free(rec.frames);
  renderer_free(&r);
  return ok;
}

int ct_cli_render(int argc, char** argv) {
  render_opts o;
  ct_walkexp_def def;
  cJSON* run = NULL;
  char err[16384], run_path[PATH_SZ];
  struct stat sb;
  const char* display;
  int rc;

  if ((rc = parse_args(argc, argv, &o)) >= 0) return rc;
  g_quiet = o.quiet;

  // RUN_DIR/run.json (or the file itself)
  if (stat(o.run, &sb) == 0 && S_ISREG(sb.st_mode))
    snprintf(run_path, sizeof(run_path), "%s", o.run);
  else if (snprintf(run_path, sizeof(run_path), "%s/run.json", o.run) >= (int)sizeof(run_path))
    return usage_error("RUN_DIR name too long");
  if (!read_run(run_path, &def, &run, err, (int)sizeof(err))) {
    fprintf(stderr, "ct render: %s\n", err);
    return 1;
  }

  // what the outputs need, before anything is written
  if (o.video && !find_program("ffmpeg")) {
    fprintf(stderr, "ct render: ffmpeg not found on PATH: --video needs it (Debian: apt-get "
            "install ffmpeg; or render --stills --foot only)\n");
    cJSON_Delete(run);
    return 1;
  }
  display = getenv("DISPLAY");
  if (!display || !display[0]) {
    fprintf(stderr, "ct render: no X server: DISPLAY is not set. MuJoCo renders through an "
            "OpenGL context of an X display; headless, run it under a virtual one:\n"
            "  xvfb-run -a ct render %s -o %s ...\n", o.run, o.outdir);
    cJSON_Delete(run);
    return 1;
  }

  mju_user_error = mujoco_error;
  mju_user_warning = mujoco_warning;
  rc = render_all(&o, run_path, &def, run, err, (int)sizeof(err)) ? 0 : 1;
  if (rc) {
    fprintf(stderr, "ct render: %s\n", err);
    tmp_cleanup();
  }
  mju_user_error = NULL;
  mju_user_warning = NULL;
  cJSON_Delete(run);
  return rc;
}

#endif  // CT_HAVE_RENDER
