// render_encode.c: the video of `ct render`: its frames as PNG in a temporary folder (drawn by
// render_draw.c, written and registered by render_files.c), encoded by ffmpeg into H.264 MP4
// and GIF; everything is written under a temporary name and renamed once complete, and
// removed on any error. docs/render.md.
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "render.h"
#include "ct/base/ct_io.h"

// ---------------------------------------------------------------- ffmpeg
int render_find_program(const char* prog) {
  const char* path = getenv("PATH");
  char dir[RENDER_PATH_SZ], file[RENDER_PATH_SZ + 64];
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
  char in[RENDER_PATH_SZ + 32], start[32], rate[32], palette[RENDER_PATH_SZ + 32], vf[256];
  char mp4[RENDER_PATH_SZ], mp4_tmp[RENDER_PATH_SZ + 32];
  char gif[RENDER_PATH_SZ], gif_tmp[RENDER_PATH_SZ + 32];
  snprintf(in, sizeof(in), "%s/%%05d.png", frames_dir);
  snprintf(palette, sizeof(palette), "%s/palette.png", frames_dir);
  snprintf(start, sizeof(start), "%d", a);
  snprintf(rate, sizeof(rate), "%.9g", fps);
  snprintf(mp4, sizeof(mp4), "%s/video.mp4", outdir);
  snprintf(gif, sizeof(gif), "%s/video.gif", outdir);
  if (ct_atomic_tmp(mp4, mp4_tmp, sizeof(mp4_tmp), err, err_sz) != CT_OK ||
      ct_atomic_tmp(gif, gif_tmp, sizeof(gif_tmp), err, err_sz) != CT_OK)
    return 0;

  // H.264 needs an even size for yuv420p: crop the odd last column or row
  {
    char* argv[] = {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", rate,
                    "-start_number", start, "-i", in, "-vf",
                    "crop=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-preset",
                    "veryfast", "-crf", "20", "-pix_fmt", "yuv420p", "-threads", "2",
                    "-movflags", "+faststart", "-f", "mp4", mp4_tmp, NULL};
    render_tmp_add(mp4_tmp);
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
    render_tmp_add(gif_tmp);
    if (!run_program(argv, err, err_sz)) return 0;
  }
  if (ct_atomic_commit(mp4_tmp, mp4, err, err_sz) != CT_OK ||
      ct_atomic_commit(gif_tmp, gif, err, err_sz) != CT_OK)
    return 0;
  render_tmp_forget(mp4_tmp);
  render_tmp_forget(gif_tmp);
  return 1;
}

// ---------------------------------------------------------------- the video
// draw the frames [a, b) as dir/%05d.png (dir: a new temporary frames folder)
static int write_frames(renderer* r, const render_recorder* rec, int a, int b,
                        const char* mode, const char* dir, int quiet, char* err, int err_sz) {
  char left[256], right[512];
  if (mkdir(dir, 0777) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot create (%s)", dir, strerror(errno));
    return 0;
  }
  render_tmp_frames(dir, a, a);
  if (!quiet && !isatty(2))
    fprintf(stderr, "ct render: video: %d frames of %dx%d\n", b - a, r->w, r->h);
  for (int k = a; k < b; k++) {
    char file[RENDER_PATH_SZ + 32];
    render_load_frame(r, rec, k);
    render_build_scene(r, RENDER_VIEW_TRACK, 1);
    snprintf(left, sizeof(left), "t\nmode\n");
    snprintf(right, sizeof(right), "%.2f s\n%s\ntrainee solid, coach ghost", rec->frames[k].t,
             mode);
    render_draw(r, left, right);
    snprintf(file, sizeof(file), "%s/%05d.png", dir, k);
    render_tmp_frames(dir, a, k + 1);
    if (!render_write_png(r->rgb, r->w, r->h, file, 1, err, err_sz)) return 0;
    if (!quiet && isatty(2) && ((k - a) % 20 == 0 || k == b - 1))
      fprintf(stderr, "\rct render: frame %d/%d", k - a + 1, b - a);
  }
  if (!quiet && isatty(2)) fprintf(stderr, "\n");
  return 1;
}

// the encoded frames of dir kept as outdir/frames (replacing those of an earlier render of a
// run of count frames)
static int keep_frames_dir(const char* dir, const char* outdir, int b, int count, char* err,
                           int err_sz) {
  char kept[RENDER_PATH_SZ], pal[RENDER_PATH_SZ + 32];
  struct stat sb;
  snprintf(kept, sizeof(kept), "%s/frames", outdir);
  if (stat(kept, &sb) == 0) render_remove_frames(kept, 0, count > b ? count : b);
  snprintf(pal, sizeof(pal), "%s/palette.png", dir);
  remove(pal);
  if (rename(dir, kept) != 0) {
    snprintf(err, (size_t)err_sz, "%s: cannot keep the frames (%s; is it a non-empty "
             "folder of other files?)", kept, strerror(errno));
    return 0;
  }
  return 1;
}

int render_video(renderer* r, const render_recorder* rec, int a, int b, double fps,
                 double gif_fps, const char* mode, const char* outdir, int keep_frames,
                 int quiet, char* err, int err_sz) {
  char dir[RENDER_PATH_SZ];
  if (snprintf(dir, sizeof(dir), "%s/frames.tmp.%ld", outdir, (long)getpid()) >=
      (int)sizeof(dir) - 16) {
    snprintf(err, (size_t)err_sz, "%s: output directory name too long", outdir);
    return 0;
  }
  if (!write_frames(r, rec, a, b, mode, dir, quiet, err, err_sz)) return 0;
  if (!encode_video(dir, a, fps, gif_fps, r->w, outdir, err, err_sz)) return 0;
  if (keep_frames) {
    if (!keep_frames_dir(dir, outdir, b, rec->count, err, err_sz)) return 0;
  } else {
    render_remove_frames(dir, a, b);
  }
  render_tmp_frames(NULL, 0, 0);
  return 1;
}
