// ct render: pictures and videos of a walk run (docs/render.md). This file is the subcommand:
// its arguments, the run.json it reads, the outputs it asks for and the render.json that lists
// them. The work is done by the parts of render.h: the replay (render_replay.c: the run again
// from the effective config its run.json records, every frame's qpos kept), the event choice
// (render_events.c: which frames the stills show), the renderer (render_draw.c: MuJoCo's
// renderer in the OpenGL context of a hidden GLFW window under an X server, Xvfb when
// headless: the TRAINEE solid, the COACH as a translucent ghost over it) and the encoder
// (render_encode.c: PNG output, the video through ffmpeg, temporary files). Those files need
// GLFW, OpenGL and libpng; without them (CT_HAVE_RENDER undefined) `ct render` only says so.
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cli_opts.h"

static const ct_cli_opt opts[] = {
    {'o', "out", "DIR", "output directory (required, created when needed)"},
    {0, "stills", NULL,
     "OUTDIR/heel_strike.png and OUTDIR/toe_off.png: the first right\n"
     "heel strike and toe-off after 0.5 s (the touchdown and lift-off\n"
     "of the trainee's right foot by the metrics' gait-event rule, with\n"
     "metrics.contact_height), close to the right foot"},
    {0, "video", NULL,
     "every frame of [A, B) to OUTDIR/video.mp4 (H.264) and\n"
     "OUTDIR/video.gif (at most 25 fps, at most 640 pixels wide), the\n"
     "camera tracking the pelvis; needs ffmpeg"},
    {0, "foot", NULL,
     "OUTDIR/foot_points.png: the trainee's right foot in a stance frame\n"
     "with its four constrained points (paper Fig. 6)"},
    {0, "frames", "A:B", "video frames A (included) to B (excluded); default all (A: or :B)"},
    {0, "size", "WxH", "image size in pixels; default 1280x720"},
    {0, "fps", "N",
     "video playback rate, frames per second; default the run's fps\n"
     "(real time); lower values give slow motion"},
    {0, "keep-frames", NULL, "keep the video frames as OUTDIR/frames/%05d.png"},
    {'q', "quiet", NULL, "no progress or notes on stderr"},
};
#define NOPTS (int)(sizeof(opts) / sizeof(opts[0]))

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
          "options:\n");
  ct_cli_print_options(out, opts, NOPTS);
  fprintf(out,
          "\n"
          "Needs an X server (DISPLAY): headless, run `xvfb-run -a ct render ...`.\n"
          "exit status: 0 success, 1 error (run.json missing or not a walk run, no X server,\n"
          "ffmpeg missing, rendering or I/O error), 2 usage error\n");
}

#ifndef CT_HAVE_RENDER

int ct_cli_render(int argc, char** argv) {
  ct_cli_args a;
  int rc_args = ct_cli_parse("render", opts, NOPTS, 1, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  fprintf(stderr,
          "ct render: this ct was built without rendering support (configured with\n"
          "-DCT_RENDER=OFF, or CMake did not find GLFW 3, OpenGL and libpng: install\n"
          "libglfw3-dev libgl-dev libpng-dev, see scripts/deps, and rebuild)\n");
  return 1;
}

#else  // CT_HAVE_RENDER

#include "ct/base/ct_io.h"
#include "ct/base/ct_json.h"
#include "ct/base/ct_version.h"
#include "ct/exp/ct_walkexp.h"
#include "render.h"

// ---------------------------------------------------------------- options
typedef struct render_opts_ {
  const char* run;        // RUN_DIR or its run.json
  const char* outdir;     // OUTDIR
  int stills, video, foot, keep_frames, quiet;
  int frame_a, frame_b;   // video range [A, B); -1 = default (0, all)
  int width, height;      // pixels
  double fps;             // video playback rate, frames/s; 0 = the run's fps
} render_opts;

// ---------------------------------------------------------------- MuJoCo's messages
static int g_quiet = 0;

// a fatal MuJoCo error: the temporary files removed (the handler must not return)
static void mujoco_error(const char* msg) {
  fprintf(stderr, "ct render: MuJoCo error: %s\n", msg);
  render_tmp_cleanup();
  exit(1);
}

static void mujoco_warning(const char* msg) {
  if (!g_quiet) fprintf(stderr, "ct render: MuJoCo warning: %s\n", msg);
}

// ---------------------------------------------------------------- arguments
static int usage_error(const char* msg) { return ct_cli_usage_error("render", msg); }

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

// returns -1 to go on, else the exit status
static int parse_args(int argc, char** argv, render_opts* o) {
  ct_cli_args a;
  const char* v;
  char msg[256];
  memset(o, 0, sizeof(*o));
  o->frame_a = o->frame_b = -1;
  o->width = 1280;
  o->height = 720;
  int rc_args = ct_cli_parse("render", opts, NOPTS, 1, usage, argc, argv, &a);
  if (rc_args >= 0) return rc_args;
  o->run = a.npos ? a.pos[0] : NULL;
  o->outdir = ct_cli_get(opts, NOPTS, &a, "out");
  o->stills = ct_cli_get(opts, NOPTS, &a, "stills") != NULL;
  o->video = ct_cli_get(opts, NOPTS, &a, "video") != NULL;
  o->foot = ct_cli_get(opts, NOPTS, &a, "foot") != NULL;
  o->keep_frames = ct_cli_get(opts, NOPTS, &a, "keep-frames") != NULL;
  o->quiet = ct_cli_get(opts, NOPTS, &a, "quiet") != NULL;
  if ((v = ct_cli_get(opts, NOPTS, &a, "frames")) && !parse_range(v, &o->frame_a, &o->frame_b)) {
    snprintf(msg, sizeof(msg), "--frames needs A:B with 0 <= A < B (got '%s')", v);
    return usage_error(msg);
  }
  if ((v = ct_cli_get(opts, NOPTS, &a, "size")) && !parse_size(v, &o->width, &o->height)) {
    snprintf(msg, sizeof(msg), "--size needs WxH, each in [16, 8192] (got '%s')", v);
    return usage_error(msg);
  }
  if ((v = ct_cli_get(opts, NOPTS, &a, "fps"))) {
    char* end = NULL;
    o->fps = strtod(v, &end);
    if (!end || *end || !(o->fps > 0 && o->fps <= 1000)) {
      snprintf(msg, sizeof(msg), "--fps needs a number in (0, 1000] (got '%s')", v);
      return usage_error(msg);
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
  char src[RENDER_PATH_SZ + 16];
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
// ---------------------------------------------------------------- the outputs
static void add_frame_info(cJSON* o, const char* file, int k, double t) {
  cJSON_AddStringToObject(o, "file", file);
  cJSON_AddNumberToObject(o, "frame", k);
  cJSON_AddNumberToObject(o, "t", t);
}

// the video range [*a, *b) of the options within the run's frames
static int video_range(const render_opts* o, const render_recorder* rec, int* a, int* b,
                       char* err, int err_sz) {
  if (o->frame_a >= 0) *a = o->frame_a;
  if (o->frame_b >= 0) *b = o->frame_b;
  if (o->video && *a >= rec->count) {
    snprintf(err, (size_t)err_sz, "--frames %d:%d: the run has %d frames (0 to %d)", *a, *b,
             rec->count, rec->count - 1);
    return 0;
  }
  if (*b > rec->count) {
    if (o->video && !o->quiet)
      fprintf(stderr, "ct render: --frames: the run has %d frames: video frames %d to %d\n",
              rec->count, *a, rec->count - 1);
    *b = rec->count;
  }
  return 1;
}

// the video of [a, b) and its entry in render.json
static int add_video(renderer* r, const render_recorder* rec, const render_opts* o, int a,
                     int b, double fps, const char* mode, cJSON* out, cJSON* files, char* err,
                     int err_sz) {
  double gif_fps = fps < 25 ? fps : 25;
  cJSON* v;
  if (!render_video(r, rec, a, b, fps, gif_fps, mode, o->outdir, o->keep_frames, o->quiet, err,
                    err_sz))
    return 0;
  v = cJSON_AddObjectToObject(out, "video");
  cJSON_AddItemToArray(files, cJSON_CreateString("video.mp4"));
  cJSON_AddItemToArray(files, cJSON_CreateString("video.gif"));
  cJSON_AddStringToObject(v, "file", "video.mp4");
  cJSON_AddStringToObject(v, "gif", "video.gif");
  cJSON_AddNumberToObject(v, "frame_begin", a);
  cJSON_AddNumberToObject(v, "frame_end", b);
  cJSON_AddNumberToObject(v, "t_begin", rec->frames[a].t);
  cJSON_AddNumberToObject(v, "t_end", rec->frames[b - 1].t);
  cJSON_AddNumberToObject(v, "fps", fps);
  cJSON_AddNumberToObject(v, "gif_fps", gif_fps);
  if (o->keep_frames)
    cJSON_AddStringToObject(v, "frames_dir", "frames");
  else
    cJSON_AddNullToObject(v, "frames_dir");
  return 1;
}

// the stills: the first right heel strike and toe-off (render_events.c), close to the foot
static int add_stills(renderer* r, const render_recorder* rec, const render_opts* o,
                      const ct_walkexp_def* def, const char* mode, cJSON* out, cJSON* files,
                      char* err, int err_sz) {
  static const char* const names[2] = {"heel_strike", "toe_off"};
  static const char* const titles[2] = {"right heel strike", "right toe-off"};
  char left[256], right[512];
  for (int kind = 0; kind < 2; kind++) {
    render_pick p = render_pick_event(rec, kind, def->metrics.contact_height, def->fps);
    char file[64];
    cJSON* s = cJSON_AddObjectToObject(out, names[kind]);
    snprintf(file, sizeof(file), "%s.png", names[kind]);
    if (!o->quiet && (!p.after_min || p.body != CT_BODY_TRAINEE))
      fprintf(stderr, "ct render: note: no %s of the trainee after %.1f s in the run: %s "
              "(frame %d)\n", titles[kind], p.t_min, p.event, p.frame);
    render_load_frame(r, rec, p.frame);
    render_build_scene(r, RENDER_VIEW_FOOT_SIDE, 1);
    snprintf(left, sizeof(left), "%s\nt\nmode\n", titles[kind]);
    snprintf(right, sizeof(right), "frame %d\n%.2f s\n%s\ntrainee solid, coach ghost",
             p.frame, rec->frames[p.frame].t, mode);
    if (!render_write_image(r, o->outdir, file, left, right, err, err_sz)) return 0;
    cJSON_AddItemToArray(files, cJSON_CreateString(file));
    add_frame_info(s, file, p.frame, rec->frames[p.frame].t);
    cJSON_AddStringToObject(s, "event", p.event);
    if (p.body >= 0)
      cJSON_AddStringToObject(s, "foot", p.body == CT_BODY_TRAINEE ? "trainee" : "coach");
    else
      cJSON_AddNullToObject(s, "foot");
    cJSON_AddNumberToObject(s, "t_min", p.t_min);
    cJSON_AddBoolToObject(s, "after_t_min", p.after_min);
    cJSON_AddBoolToObject(s, "gait_event", p.gait_event);
    cJSON_AddNumberToObject(s, "contact_height_m", p.contact_height);
    cJSON_AddNumberToObject(s, "min_stance_s", p.min_stance_s);
    cJSON_AddNumberToObject(s, "min_swing_s", p.min_swing_s);
    cJSON_AddNumberToObject(s, "stance_s", p.stance_s);
    cJSON_AddNumberToObject(s, "stance_share", p.stance_share);
  }
  return 1;
}

// the foot: the four points of a stance frame (render_events.c), the coach not drawn
static int add_foot(renderer* r, const render_recorder* rec, const render_opts* o,
                    const ct_walkexp_def* def, cJSON* out, cJSON* files, char* err,
                    int err_sz) {
  int k = render_pick_stance(rec, def->metrics.contact_height, def->fps);
  cJSON *s = cJSON_AddObjectToObject(out, "foot_points"), *pts;
  char left[256], right[512];
  render_load_frame(r, rec, k);
  render_build_scene(r, RENDER_VIEW_FOOT_CLOSE, 0);
  snprintf(left, sizeof(left), "right foot\nt\n");
  snprintf(right, sizeof(right), "the four points of the floor constraint (Fig. 6)\n"
           "%.2f s (frame %d)\n", rec->frames[k].t, k);
  if (!render_write_image(r, o->outdir, "foot_points.png", left, right, err, err_sz)) return 0;
  cJSON_AddItemToArray(files, cJSON_CreateString("foot_points.png"));
  add_frame_info(s, "foot_points.png", k, rec->frames[k].t);
  pts = cJSON_AddObjectToObject(s, "points_m");
  for (int p = 0; p < 4; p++) {
    const mjtNum* x = r->dt->site_xpos + 3 * r->map.site[0][p];
    double xyz[3] = {x[0], x[1], x[2]};
    cJSON_AddItemToObject(pts, ct_walker_point_name(p), cJSON_CreateDoubleArray(xyz, 3));
  }
  return 1;
}

// what was written: OUTDIR/render.json, atomically
static int write_render_json(const cJSON* out, const char* outdir, int quiet, char* err,
                             int err_sz) {
  char path[RENDER_PATH_SZ + 16];
  char* text = cJSON_Print(out);
  ct_status st;
  snprintf(path, sizeof(path), "%s/render.json", outdir);
  if (!text) {
    snprintf(err, (size_t)err_sz, "%s: cannot format", path);
    return 0;
  }
  st = ct_write_atomic(path, text, strlen(text), err, err_sz);
  cJSON_free(text);
  if (st != CT_OK) return 0;
  if (!quiet) fprintf(stderr, "ct render: wrote %s\n", path);
  return 1;
}

// ---------------------------------------------------------------- the command
static int render_all(const render_opts* o, const char* run_path, ct_walkexp_def* def,
                      const cJSON* run, char* err, int err_sz) {
  renderer r;
  render_recorder rec;
  cJSON *out = NULL, *files;
  int ok = 0, nframes = (int)llround(def->duration * def->fps);
  int a = 0, b = nframes;
  const char* mode = ct_walk_mode_names[def->walk.mode];
  double fps = o->fps > 0 ? o->fps : def->fps;

  memset(&rec, 0, sizeof(rec));
  if (!renderer_init(&r, def, o->width, o->height, o->quiet, err, err_sz)) goto end;

  // replay the run, keeping every frame
  if (!render_replay(def, run, run_path, r.m->nq, nframes, o->quiet, &rec, err, err_sz))
    goto end;
  if (!video_range(o, &rec, &a, &b, err, err_sz)) goto end;

  if (ct_mkdir_p(o->outdir, err, err_sz) != CT_OK) goto end;
  out = cJSON_CreateObject();
  cJSON_AddStringToObject(out, "run", run_path);
  cJSON_AddStringToObject(out, "version", CT_VERSION_STRING);
  cJSON_AddStringToObject(out, "mode", mode);
  cJSON_AddNumberToObject(out, "width", r.w);
  cJSON_AddNumberToObject(out, "height", r.h);
  cJSON_AddNumberToObject(out, "run_fps", def->fps);
  cJSON_AddNumberToObject(out, "run_frames", rec.count);
  files = cJSON_AddArrayToObject(out, "files");

  if (o->video && !add_video(&r, &rec, o, a, b, fps, mode, out, files, err, err_sz)) goto end;
  if (o->stills && !add_stills(&r, &rec, o, def, mode, out, files, err, err_sz)) goto end;
  if (o->foot && !add_foot(&r, &rec, o, def, out, files, err, err_sz)) goto end;
  if (!write_render_json(out, o->outdir, o->quiet, err, err_sz)) goto end;
  ok = 1;

end:
  cJSON_Delete(out);
  render_recorder_free(&rec);
  renderer_free(&r);
  return ok;
}

int ct_cli_render(int argc, char** argv) {
  render_opts o;
  ct_walkexp_def def;
  cJSON* run = NULL;
  char err[16384], run_path[RENDER_PATH_SZ];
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
  if (o.video && !render_find_program("ffmpeg")) {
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
    render_tmp_cleanup();
  }
  mju_user_error = NULL;
  mju_user_warning = NULL;
  cJSON_Delete(run);
  return rc;
}

#endif  // CT_HAVE_RENDER
