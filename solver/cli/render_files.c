// render_files.c: the files of `ct render` (render.h): the PNG writer (libpng) and the
// registry of temporary files, every file being written under a temporary name and renamed
// once complete, and removed on any error (also from the MuJoCo error handler, which must not
// return). docs/render.md. The lowest file of the renderer: it calls neither render_draw.c
// nor render_encode.c.
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <png.h>

#include "render.h"

#define MAX_TMP 8

// ---------------------------------------------------------------- temporary files
// everything written under a temporary name, removed on any error (also from the MuJoCo
// error handler, which must not return)
static struct {
  char file[MAX_TMP][RENDER_PATH_SZ + 64];   // temporary files not yet renamed
  char frames_dir[RENDER_PATH_SZ];           // temporary frames directory ("" = none)
  int frame_a, frame_b;                      // frame files written in it: [a, b)
} g_tmp;

void render_tmp_add(const char* path) {
  for (int i = 0; i < MAX_TMP; i++)
    if (!g_tmp.file[i][0]) {
      snprintf(g_tmp.file[i], sizeof(g_tmp.file[i]), "%s", path);
      return;
    }
}

void render_tmp_forget(const char* path) {
  for (int i = 0; i < MAX_TMP; i++)
    if (!strcmp(g_tmp.file[i], path)) g_tmp.file[i][0] = 0;
}

// remove the frame files [a, b) and the palette of a frames directory, then the directory
void render_remove_frames(const char* dir, int a, int b) {
  char p[RENDER_PATH_SZ + 32];
  for (int k = a; k < b; k++) {
    snprintf(p, sizeof(p), "%s/%05d.png", dir, k);
    remove(p);
  }
  snprintf(p, sizeof(p), "%s/palette.png", dir);
  remove(p);
  rmdir(dir);
}

void render_tmp_frames(const char* dir, int a, int b) {
  snprintf(g_tmp.frames_dir, sizeof(g_tmp.frames_dir), "%s", dir ? dir : "");
  g_tmp.frame_a = a;
  g_tmp.frame_b = b;
}

void render_tmp_cleanup(void) {
  for (int i = 0; i < MAX_TMP; i++)
    if (g_tmp.file[i][0]) {
      remove(g_tmp.file[i]);
      g_tmp.file[i][0] = 0;
    }
  if (g_tmp.frames_dir[0]) render_remove_frames(g_tmp.frames_dir, g_tmp.frame_a, g_tmp.frame_b);
  g_tmp.frames_dir[0] = 0;
}

// ---------------------------------------------------------------- PNG
int render_write_png(const unsigned char* rgb, int w, int h, const char* path, int fast,
                     char* err, int err_sz) {
  png_image img;
  memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  img.width = (png_uint_32)w;
  img.height = (png_uint_32)h;
  img.format = PNG_FORMAT_RGB;
  img.flags = fast ? PNG_IMAGE_FLAG_FAST : 0;
  if (!png_image_write_to_file(&img, path, 0, rgb, -(png_int_32)(3 * w), NULL)) {
    snprintf(err, (size_t)err_sz, "%s: cannot write the PNG (%s)", path, img.message);
    png_image_free(&img);
    return 0;
  }
  return 1;
}
