// render.h: the parts of `ct render` (docs/render.md), internal to solver/cli. The subcommand
// (cli_render.c: arguments, run.json, render.json) drives four files, one seam each:
//   render_replay.c  the replay: the run again, every frame's qpos kept (the recorder)
//   render_events.c  the event choice: which frames the stills and the foot picture show
//   render_draw.c    the renderer: GL context, scene (trainee, coach ghost, points), pixels
//   render_encode.c  the encoder: temporary files, PNG output, the video through ffmpeg
// Only these files need GLFW, OpenGL and libpng; CMake compiles the render_*.c files only
// when it found them (with CT_HAVE_RENDER=1), cli_render.c always (without them: a stub).
#ifndef CT_CLI_RENDER_H
#define CT_CLI_RENDER_H

#include <GLFW/glfw3.h>
#include <cjson/cJSON.h>
#include <mujoco/mujoco.h>

#include "ct/exp/ct_walkexp.h"
#include "ct/walk/ct_walker.h"
#include "ct/walk/ct_walkmetrics.h"

#define RENDER_PATH_SZ 4096   // bytes of a path

// ---------------------------------------------------------------- the replay (render_replay.c)
// every frame of the replay: both qpos and the validated frame
typedef struct render_recorder_ {
  int nq, cap, count;
  mjtNum* qpos;             // (cap x 2 x nq): [frame][CT_BODY_*][nq]
  ct_walk_frame* frames;    // (cap)
  int bad_nq;               // the replayed model's nq differs from ours
} render_recorder;

// Replay def (read from run_path, whose parsed run.json is run) for nframes frames into rec
// (zeroed by the caller; freed with render_recorder_free, also on failure) on a model of nq
// positions; warns (unless quiet) when the replay's metrics differ from the recorded ones.
// 0 with a message in err.
int render_replay(const ct_walkexp_def* def, const cJSON* run, const char* run_path, int nq,
                  int nframes, int quiet, render_recorder* rec, char* err, int err_sz);

// Free the recorder's frames.
void render_recorder_free(render_recorder* rec);

// ---------------------------------------------------------------- the event choice (render_events.c)
enum { RENDER_HEEL_STRIKE = 0, RENDER_TOE_OFF = 1 };

typedef struct render_pick_ {
  int frame;               // frame index
  const char* event;       // what it is: whose foot and which gait event, or the fallback
  int body;                // whose right foot's event: CT_BODY_TRAINEE or CT_BODY_COACH; -1 none
  double t_min;            // the events are looked for from t_min on, s
  int after_min;           // 1: found at t >= t_min as asked
  int gait_event;          // 1: a touchdown or lift-off of the gait-event rule (0: the fallback)
  double contact_height;   // the rule's h, m: the run's metrics.contact_height
  double min_stance_s;     // the rule's CT_GAIT_MIN_STANCE_S, s: shortest stance kept
  double min_swing_s;      // the rule's CT_GAIT_MIN_SWING_S, s: shorter lifts are merged
  double stance_s;         // how long the stance of the event lasts, s (0: the fallback)
  double stance_share;     // its least share of the longest candidate stance (render_events.c)
} render_pick;

// The frame of the still of the first right heel strike or toe-off (RENDER_*) after t_min
// (0.5 s): a touchdown or lift-off of the gait-event rule (ct_gaitevents.h, the frame rule of
// the metrics) of the trainee's right foot, with the contact height h, m, and the run's fps,
// frames/s; with the fallbacks of docs/render.md (the coach's right foot, any time, the middle
// frame).
render_pick render_pick_event(const render_recorder* rec, int kind, double h, double fps);

// The stance frame of the foot picture: the trainee's right foot in a stance of the gait-event
// rule (contact height h, m; fps frames/s), within h of the floor and flattest on it, after
// t_min (0.5 s; relaxed when no frame qualifies).
int render_pick_stance(const render_recorder* rec, double h, double fps);

// ---------------------------------------------------------------- the renderer (render_draw.c)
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

enum { RENDER_VIEW_TRACK = 0, RENDER_VIEW_FOOT_SIDE = 1, RENDER_VIEW_FOOT_CLOSE = 2 };

// The model of def (the one the run builds), a hidden window's GL context and the offscreen
// buffer of w x h pixels (clamped to what OpenGL allows, with a message); 0 with a message in
// err (r is then freed with renderer_free).
int renderer_init(renderer* r, const ct_walkexp_def* def, int w, int h, int quiet, char* err,
                  int err_sz);

// Free everything renderer_init made.
void renderer_free(renderer* r);

// Load the coach and the trainee of frame k, forward kinematics done.
void render_load_frame(renderer* r, const render_recorder* rec, int k);

// The scene of the loaded frame from one view (RENDER_VIEW_*); ghost: add the coach.
void render_build_scene(renderer* r, int view, int ghost);

// Render the scene with a caption (two columns, may be NULL) into r->rgb.
void render_draw(renderer* r, const char* left, const char* right);

// Render the scene with a caption to OUTDIR/name (a PNG) through a temporary file.
int render_write_image(renderer* r, const char* outdir, const char* name, const char* left,
                       const char* right, char* err, int err_sz);

// ---------------------------------------------------------------- the encoder (render_encode.c)
// Temporary files: registered when created, removed by render_tmp_cleanup (on any error,
// also from MuJoCo's error handler), forgotten once renamed.
void render_tmp_add(const char* path);
void render_tmp_forget(const char* path);
void render_tmp_cleanup(void);
// The temporary frames directory and its frame files [a, b) (dir NULL: none any more).
void render_tmp_frames(const char* dir, int a, int b);
// Remove the frame files [a, b) and the palette of a frames directory, then the directory.
void render_remove_frames(const char* dir, int a, int b);

// Write rgb (w x h x 3, bottom row first) as a PNG; fast: favour speed over size.
int render_write_png(const unsigned char* rgb, int w, int h, const char* path, int fast,
                     char* err, int err_sz);

// 1 when an executable named prog is on PATH.
int render_find_program(const char* prog);

// The video: every frame of [a, b) drawn with the camera tracking the pelvis (caption: the
// time and mode) into a temporary frames folder of outdir, then encoded by ffmpeg into
// outdir/video.mp4 at fps and outdir/video.gif at gif_fps, frames/s; the frames are then
// kept as outdir/frames (keep_frames) or removed. 0 with a message in err.
int render_video(renderer* r, const render_recorder* rec, int a, int b, double fps,
                 double gif_fps, const char* mode, const char* outdir, int keep_frames,
                 int quiet, char* err, int err_sz);

#endif
