#define _POSIX_C_SOURCE 200809L  // strcasecmp
#include "ct/motion/ct_bvh.h"

#include "ct/base/ct_clock.h"
#include "ct/base/ct_io.h"
#include "ct/math/ct_mat3.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>


static const char* const channel_names[6] = {"Xposition", "Yposition", "Zposition",
                                             "Xrotation", "Yrotation", "Zrotation"};

// ---------------------------------------------------------------- the reader

typedef struct reader_ {
  const char* s;     // cursor
  int line;          // line of the cursor (1-based)
  const char* name;  // file name for messages
  char* err;
  int err_sz;
  char tok[256];     // the last token
  int tok_line;      // its line
} reader;

static ct_status fail(reader* r, int line, const char* fmt, ...)
    __attribute__((format(printf, 3, 4)));

static ct_status fail(reader* r, int line, const char* fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof(msg), fmt, ap);
  va_end(ap);
  if (r->err && r->err_sz > 0) snprintf(r->err, (size_t)r->err_sz, "%s:%d: %s", r->name, line, msg);
  return CT_ERR_CONFIG;
}

// next whitespace-separated token ('{' and '}' stand alone); 0 at the end of the text
static int next_token(reader* r) {
  int n = 0;
  while (*r->s == ' ' || *r->s == '\t' || *r->s == '\r' || *r->s == '\n') {
    if (*r->s == '\n') r->line++;
    r->s++;
  }
  r->tok_line = r->line;
  if (!*r->s) {
    r->tok[0] = 0;
    return 0;
  }
  if (*r->s == '{' || *r->s == '}') {
    r->tok[0] = *r->s++;
    r->tok[1] = 0;
    return 1;
  }
  while (*r->s && !strchr(" \t\r\n{}", *r->s)) {
    if (n < (int)sizeof(r->tok) - 1) r->tok[n++] = *r->s;
    r->s++;
  }
  r->tok[n] = 0;
  return 1;
}

// the name after ROOT or JOINT: the rest of the line up to a '{', its spaces kept inside
// ("Bip01 L Thigh"), trimmed; 0 when empty
static int read_name(reader* r, char* out, int out_sz) {
  int n = 0;
  while (*r->s == ' ' || *r->s == '\t') r->s++;
  while (*r->s && *r->s != '\n' && *r->s != '{' && *r->s != '}') {
    if (n < out_sz - 1) out[n++] = *r->s;
    r->s++;
  }
  while (n > 0 && strchr(" \t\r", out[n - 1])) n--;
  out[n] = 0;
  return n > 0;
}

// a finite number from a whole token
static int parse_number(const char* tok, double* out) {
  char* end;
  errno = 0;
  *out = strtod(tok, &end);
  return tok[0] && *end == 0 && errno != ERANGE && isfinite(*out);
}

static ct_status expect(reader* r, const char* what, const char* context) {
  if (!next_token(r)) return fail(r, r->tok_line, "unexpected end of file, expected '%s' %s", what, context);
  if (strcasecmp(r->tok, what) != 0)  // keywords in any case, as Blender reads them
    return fail(r, r->tok_line, "expected '%s' %s, found '%s'", what, context, r->tok);
  return CT_OK;
}

static ct_status read_numbers(reader* r, double* v, int n, const char* context) {
  for (int i = 0; i < n; i++) {
    if (!next_token(r)) return fail(r, r->tok_line, "unexpected end of file in %s", context);
    if (!parse_number(r->tok, &v[i]))
      return fail(r, r->tok_line, "%s: '%s' is not a number", context, r->tok);
  }
  return CT_OK;
}

// the body of a ROOT or JOINT after its name: { OFFSET, CHANNELS, children }
static ct_status read_joint(reader* r, ct_bvh* b, int parent, const char* name, int line) {
  char ctx[160];
  int j, open_line;
  ct_status s;
  if (b->njoint >= CT_BVH_MAX_JOINTS)
    return fail(r, line, "joint '%s': more than %d joints", name, CT_BVH_MAX_JOINTS);
  if (strlen(name) >= CT_BVH_NAME_MAX)
    return fail(r, line, "joint name '%s' longer than %d bytes", name, CT_BVH_NAME_MAX - 1);
  if (ct_bvh_find(b, name) >= 0) return fail(r, line, "joint '%s' defined twice", name);
  j = b->njoint++;
  snprintf(b->joint[j].name, CT_BVH_NAME_MAX, "%s", name);
  b->joint[j].parent = parent;
  b->joint[j].line = line;
  snprintf(ctx, sizeof(ctx), "after joint '%s'", name);
  if ((s = expect(r, "{", ctx)) != CT_OK) return s;
  open_line = r->tok_line;
  snprintf(ctx, sizeof(ctx), "in joint '%s'", name);
  if ((s = expect(r, "OFFSET", ctx)) != CT_OK) return s;
  snprintf(ctx, sizeof(ctx), "OFFSET of joint '%s'", name);
  if ((s = read_numbers(r, b->joint[j].offset, 3, ctx)) != CT_OK) return s;
  if ((s = expect(r, "CHANNELS", ctx)) != CT_OK) return s;
  {
    double nd;
    int n;
    if (!next_token(r) || !parse_number(r->tok, &nd) || nd != floor(nd) || nd < 0 || nd > 6)
      return fail(r, r->tok_line, "CHANNELS of joint '%s': count '%s' is not an integer in [0, 6]",
                  name, r->tok);
    n = (int)nd;
    b->joint[j].nchannel = n;
    b->joint[j].first = b->nchannel;
    for (int k = 0; k < n; k++) {
      int c = -1;
      if (!next_token(r))
        return fail(r, r->tok_line, "CHANNELS of joint '%s': end of file after %d of %d", name, k, n);
      for (int q = 0; q < 6; q++)
        if (strcasecmp(r->tok, channel_names[q]) == 0) c = q;
      if (c < 0)
        return fail(r, r->tok_line, "CHANNELS of joint '%s': unknown channel '%s' (%d of %d)",
                    name, r->tok, k + 1, n);
      for (int q = 0; q < k; q++)
        if ((int)b->joint[j].channel[q] == c)
          return fail(r, r->tok_line, "CHANNELS of joint '%s': channel '%s' listed twice", name,
                      r->tok);
      b->joint[j].channel[k] = (ct_bvh_channel)c;
    }
    b->nchannel += n;
  }
  // children until the closing brace
  for (;;) {
    if (!next_token(r))
      return fail(r, r->tok_line, "unbalanced braces: joint '%s' (opened at line %d) is not closed",
                  name, open_line);
    if (strcmp(r->tok, "}") == 0) return CT_OK;
    if (strcasecmp(r->tok, "JOINT") == 0) {
      int jl = r->tok_line;
      char child[256];
      if (!read_name(r, child, (int)sizeof(child)))
        return fail(r, jl, "JOINT without a name in joint '%s'", name);
      if ((s = read_joint(r, b, j, child, jl)) != CT_OK) return s;
    } else if (strcasecmp(r->tok, "End") == 0) {
      int el = r->tok_line;
      snprintf(ctx, sizeof(ctx), "after 'End' in joint '%s'", name);
      if ((s = expect(r, "Site", ctx)) != CT_OK) return s;
      snprintf(ctx, sizeof(ctx), "after 'End Site' of joint '%s'", name);
      if (b->joint[j].has_end) return fail(r, el, "joint '%s' has two End Sites", name);
      if ((s = expect(r, "{", ctx)) != CT_OK || (s = expect(r, "OFFSET", ctx)) != CT_OK)
        return s;
      snprintf(ctx, sizeof(ctx), "End Site OFFSET of joint '%s'", name);
      if ((s = read_numbers(r, b->joint[j].end, 3, ctx)) != CT_OK) return s;
      snprintf(ctx, sizeof(ctx), "to close the End Site of joint '%s' (unbalanced braces)", name);
      if ((s = expect(r, "}", ctx)) != CT_OK) return s;
      b->joint[j].has_end = 1;
    } else if (strcasecmp(r->tok, "MOTION") == 0) {
      return fail(r, r->tok_line,
                  "unbalanced braces: MOTION inside joint '%s' (opened at line %d)", name,
                  open_line);
    } else {
      return fail(r, r->tok_line, "unknown keyword '%s' in joint '%s'", r->tok, name);
    }
  }
}

// which joint and channel a value of a frame row belongs to
static void channel_of(const ct_bvh* b, int k, char* out, int out_sz) {
  for (int j = 0; j < b->njoint; j++)
    if (k >= b->joint[j].first && k < b->joint[j].first + b->joint[j].nchannel) {
      snprintf(out, (size_t)out_sz, "joint '%s' %s", b->joint[j].name,
               channel_names[b->joint[j].channel[k - b->joint[j].first]]);
      return;
    }
  snprintf(out, (size_t)out_sz, "channel %d", k);
}

// room for frame row f in b->data (*cap rows allocated): grown as rows arrive, so that the
// Frames count of a short file cannot make it allocate more than its rows hold
static ct_status frame_room(reader* r, ct_bvh* b, int f, int* cap) {
  double* grown;
  int n = *cap;
  if (f < n) return CT_OK;
  if (n == 0)
    n = b->nframe < 64 ? b->nframe : 64;
  else
    n = n > b->nframe / 2 ? b->nframe : 2 * n;
  grown = (double*)realloc(b->data, (size_t)n * (size_t)b->nchannel * sizeof(double));
  if (!grown) {
    if (r->err && r->err_sz > 0)
      snprintf(r->err, (size_t)r->err_sz, "%s: %d frames of %d channels: out of memory", r->name,
               b->nframe, b->nchannel);
    return CT_ERR_NOMEM;
  }
  b->data = grown;
  *cap = n;
  return CT_OK;
}

// the frame rows, one per line, after the Frame Time line
static ct_status read_rows(reader* r, ct_bvh* b) {
  int f = 0, cap = 0;
  ct_status s;
  // the rest of the Frame Time line must be empty
  while (*r->s == ' ' || *r->s == '\t' || *r->s == '\r') r->s++;
  if (*r->s && *r->s != '\n') return fail(r, r->line, "unexpected text after Frame Time");
  while (*r->s) {
    const char* p;
    int n = 0, blank = 1;
    if (*r->s == '\n') {
      r->s++;
      r->line++;
    }
    if (!*r->s) break;
    // a blank line (spaces only) is skipped
    for (p = r->s; *p && *p != '\n'; p++)
      if (*p != ' ' && *p != '\t' && *p != '\r') blank = 0;
    if (blank) {
      r->s = p;
      continue;
    }
    if (f >= b->nframe)
      return fail(r, r->line, "more frame rows than Frames: %d", b->nframe);
    if ((s = frame_room(r, b, f, &cap)) != CT_OK) return s;
    // the values of this line
    while (*r->s && *r->s != '\n') {
      char tok[128];
      int len = 0;
      double v;
      while (*r->s == ' ' || *r->s == '\t' || *r->s == '\r') r->s++;
      if (!*r->s || *r->s == '\n') break;
      while (*r->s && !strchr(" \t\r\n", *r->s)) {
        if (len < (int)sizeof(tok) - 1) tok[len++] = *r->s;
        r->s++;
      }
      tok[len] = 0;
      if (n >= b->nchannel) {
        while (*r->s && *r->s != '\n') r->s++;
        n++;
        continue;  // counted, reported below
      }
      if (!parse_number(tok, &v)) {
        char ch[CT_BVH_NAME_MAX + 32];
        channel_of(b, n, ch, (int)sizeof(ch));
        return fail(r, r->line, "frame %d, value %d (%s): '%s' is not a number", f + 1, n + 1, ch,
                    tok);
      }
      b->data[(size_t)f * (size_t)b->nchannel + (size_t)n] = v;
      n++;
    }
    if (n != b->nchannel)
      return fail(r, r->line, "frame %d has %s%d values, expected %d (the channels of the hierarchy)",
                  f + 1, n > b->nchannel ? "more than " : "", n > b->nchannel ? b->nchannel : n,
                  b->nchannel);
    f++;
  }
  if (f < b->nframe)
    return fail(r, r->line, "truncated motion: %d of %d frames", f, b->nframe);
  return CT_OK;
}

// whether each joint's position channels replace its OFFSET or add to it: they replace it when
// they stay nearer to the OFFSET than to zero over the clip (summed distances over the
// frames, on the components the channels give), as in the files that write every bone's
// OFFSET into its channels; otherwise they add (the BVH rule, and a ROOT with an OFFSET).
// An OFFSET of zero makes the two readings the same (a tie reads as added).
static void position_semantics(ct_bvh* b) {
  for (int j = 0; j < b->njoint; j++) {
    ct_bvh_joint* jt = &b->joint[j];
    double dev = 0, mag = 0;
    jt->pos_abs = 0;
    for (int f = 0; f < b->nframe; f++) {
      const double* v = b->data + (size_t)f * (size_t)b->nchannel + (size_t)jt->first;
      double d2 = 0, m2 = 0;
      for (int k = 0; k < jt->nchannel; k++) {
        int c = (int)jt->channel[k];
        if (c >= CT_BVH_XROT) continue;
        d2 += (v[k] - jt->offset[c]) * (v[k] - jt->offset[c]);
        m2 += v[k] * v[k];
      }
      dev += sqrt(d2);
      mag += sqrt(m2);
    }
    jt->pos_abs = dev < mag;
  }
}

// text with a leading UTF-8 byte order mark dropped and each lone CR (classic Mac OS line ends)
// made a LF, so that the reader sees lines; NULL when out of memory
static char* normalised(const char* text) {
  size_t n;
  char* t;
  if (!strncmp(text, "\xEF\xBB\xBF", 3)) text += 3;
  n = strlen(text);
  if (!(t = (char*)malloc(n + 1))) return NULL;
  for (size_t i = 0; i <= n; i++) t[i] = (text[i] == '\r' && text[i + 1] != '\n') ? '\n' : text[i];
  return t;
}

static ct_status parse(ct_bvh* b, const char* text, const char* name, char* err, int err_sz);

ct_status ct_bvh_parse(ct_bvh* b, const char* text, const char* name, char* err, int err_sz) {
  char* t;
  ct_status s;
  if (!b || !text) return CT_ERR_ARG;
  if (!(t = normalised(text))) {
    memset(b, 0, sizeof(*b));
    snprintf(err, (size_t)err_sz, "%s: out of memory for %zu bytes", name ? name : "bvh",
             strlen(text) + 1);
    return CT_ERR_NOMEM;
  }
  s = parse(b, t, name, err, err_sz);
  free(t);
  return s;
}

static ct_status parse(ct_bvh* b, const char* text, const char* name, char* err, int err_sz) {
  reader r;
  ct_status s;
  double v;
  memset(b, 0, sizeof(*b));
  memset(&r, 0, sizeof(r));
  r.s = text;
  r.line = 1;
  r.name = name ? name : "bvh";
  r.err = err;
  r.err_sz = err_sz;
  snprintf(b->file, sizeof(b->file), "%s", r.name);

  // the hierarchy: one ROOT
  if ((s = expect(&r, "HIERARCHY", "at the start of the file")) != CT_OK) goto end;
  if (!next_token(&r)) {
    s = fail(&r, r.tok_line, "unexpected end of file, expected 'ROOT'");
    goto end;
  }
  if (strcasecmp(r.tok, "ROOT") != 0) {
    s = fail(&r, r.tok_line, "unknown keyword '%s', expected 'ROOT'", r.tok);
    goto end;
  }
  {
    int rl = r.tok_line;
    char root[256];
    if (!read_name(&r, root, (int)sizeof(root))) {
      s = fail(&r, rl, "ROOT without a name");
      goto end;
    }
    if ((s = read_joint(&r, b, -1, root, rl)) != CT_OK) goto end;
  }
  if (!next_token(&r)) {
    s = fail(&r, r.tok_line, "missing MOTION");
    goto end;
  }
  if (strcmp(r.tok, "}") == 0) {
    s = fail(&r, r.tok_line, "unbalanced braces: '}' after the root joint is closed");
    goto end;
  }
  if (strcasecmp(r.tok, "ROOT") == 0) {
    s = fail(&r, r.tok_line, "a second ROOT is not supported");
    goto end;
  }
  if (strcasecmp(r.tok, "MOTION") != 0) {
    s = fail(&r, r.tok_line, "unknown keyword '%s', expected 'MOTION'", r.tok);
    goto end;
  }

  // Frames: N and Frame Time: dt
  if (!next_token(&r) || strcasecmp(r.tok, "Frames:") != 0) {
    s = fail(&r, r.tok_line, "missing 'Frames:' after MOTION%s%s%s", r.tok[0] ? " (found '" : "",
             r.tok, r.tok[0] ? "')" : "");
    goto end;
  }
  if (!next_token(&r) || !parse_number(r.tok, &v) || v != floor(v) || v < 1 || v > 1e7) {
    s = fail(&r, r.tok_line, "Frames: '%s' is not a positive integer", r.tok);
    goto end;
  }
  b->nframe = (int)v;
  if (!next_token(&r) || strcasecmp(r.tok, "Frame") != 0 || !next_token(&r) ||
      strcasecmp(r.tok, "Time:") != 0) {
    s = fail(&r, r.tok_line, "missing 'Frame Time:' after Frames%s%s%s", r.tok[0] ? " (found '" : "",
             r.tok, r.tok[0] ? "')" : "");
    goto end;
  }
  if (!next_token(&r) || !parse_number(r.tok, &v) || !(v > 0)) {
    s = fail(&r, r.tok_line, "Frame Time: '%s' is not a positive number", r.tok);
    goto end;
  }
  if (v < CT_BVH_FRAME_TIME_MIN || v > CT_BVH_FRAME_TIME_MAX) {
    s = fail(&r, r.tok_line, "Frame Time: %.9g s is out of range [%g, %g] s (%g fps to a frame a "
             "minute)%s", v, CT_BVH_FRAME_TIME_MIN, CT_BVH_FRAME_TIME_MAX,
             1 / CT_BVH_FRAME_TIME_MIN,
             v > CT_BVH_FRAME_TIME_MAX ? "; it is the time between two frames, not a frame rate" : "");
    goto end;
  }
  b->frame_time = v;
  if (b->nchannel == 0) {
    s = fail(&r, r.tok_line, "the hierarchy has no channels");
    goto end;
  }
  if ((s = read_rows(&r, b)) != CT_OK) goto end;

  position_semantics(b);
  // rotations in radians
  for (int j = 0; j < b->njoint; j++)
    for (int k = 0; k < b->joint[j].nchannel; k++)
      if (b->joint[j].channel[k] >= CT_BVH_XROT)
        for (int f = 0; f < b->nframe; f++)
          b->data[(size_t)f * (size_t)b->nchannel + (size_t)(b->joint[j].first + k)] *= CT_PI / 180;

end:
  if (s != CT_OK) ct_bvh_free(b);
  return s;
}

ct_status ct_bvh_load(ct_bvh* b, const char* path, char* err, int err_sz) {
  char* text;
  size_t n;
  ct_status s;
  if (!b || !path) return CT_ERR_ARG;
  memset(b, 0, sizeof(*b));
  if (!(text = ct_read_file(path, &n, err, err_sz))) return CT_ERR_IO;
  if (memchr(text, 0, n)) {
    free(text);
    snprintf(err, (size_t)err_sz, "%s: binary data (a NUL byte) in a text format", path);
    return CT_ERR_CONFIG;
  }
  s = ct_bvh_parse(b, text, path, err, err_sz);
  free(text);
  return s;
}

void ct_bvh_free(ct_bvh* b) {
  if (!b) return;
  free(b->data);
  b->data = NULL;
}

int ct_bvh_find(const ct_bvh* b, const char* name) {
  for (int j = 0; j < b->njoint; j++)
    if (strcmp(b->joint[j].name, name) == 0) return j;
  return -1;
}

double ct_bvh_duration(const ct_bvh* b) { return (b->nframe - 1) * b->frame_time; }

// ---------------------------------------------------------------- rotations

// shortest-arc slerp from q0 to q1 at a in [0, 1]
static void quat_slerp(double out[4], const double q0[4], const double q1[4], double a) {
  double d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3], sgn = 1, w0, w1, n;
  if (d < 0) {
    d = -d;
    sgn = -1;
  }
  if (d > 0.9995) {
    w0 = 1 - a;
    w1 = a;
  } else {
    double th = acos(d), st = sin(th);
    w0 = sin((1 - a) * th) / st;
    w1 = sin(a * th) / st;
  }
  for (int i = 0; i < 4; i++) out[i] = w0 * q0[i] + sgn * w1 * q1[i];
  n = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
  for (int i = 0; i < 4; i++) out[i] /= n;
}

// local frame of joint j from channel values v (the joint's own slice of a row)
static void joint_frame(const ct_bvh_joint* jt, const double* v, double R[9], double p[3]) {
  double A[9];
  R[0] = R[4] = R[8] = 1;
  R[1] = R[2] = R[3] = R[5] = R[6] = R[7] = 0;
  for (int i = 0; i < 3; i++) p[i] = jt->offset[i];
  for (int k = 0; k < jt->nchannel; k++) {
    int c = (int)jt->channel[k];
    if (c < CT_BVH_XROT) {
      p[c] = jt->pos_abs ? v[k] : p[c] + v[k];
    } else {
      ctu_mat3_axis(A, c - CT_BVH_XROT, v[k]);
      ctu_mat3_mul(R, R, A);
    }
  }
}

void ct_bvh_local(const ct_bvh* b, double t, ct_bvh_interp interp, double R[][9], double p[][3]) {
  double u = t / b->frame_time, a;
  int i;
  const double *r0, *r1;
  if (!(u > 0)) u = 0;  // NaN too
  if (u > b->nframe - 1) u = b->nframe - 1;  // after the clip (inf too): before the int cast
  i = (int)floor(u);
  if (i > b->nframe - 2) i = b->nframe - 2;
  if (i < 0) i = 0;
  a = u - i;
  if (a > 1) a = 1;
  if (b->nframe == 1) a = 0;
  r0 = b->data + (size_t)i * (size_t)b->nchannel;
  r1 = b->nframe > 1 ? r0 + b->nchannel : r0;
  for (int j = 0; j < b->njoint; j++) {
    const ct_bvh_joint* jt = &b->joint[j];
    double v[6];
    if (interp == CT_BVH_LINEAR || a == 0) {
      for (int k = 0; k < jt->nchannel; k++)
        v[k] = (1 - a) * r0[jt->first + k] + a * r1[jt->first + k];
      joint_frame(jt, v, R[j], p[j]);
    } else {
      double R0[9], R1[9], p0[3], p1[3], q0[4], q1[4], q[4];
      joint_frame(jt, r0 + jt->first, R0, p0);
      joint_frame(jt, r1 + jt->first, R1, p1);
      ctu_mat3_to_quat(q0, R0);
      ctu_mat3_to_quat(q1, R1);
      quat_slerp(q, q0, q1, a);
      ctu_mat3_from_quat(R[j], q);
      for (int k = 0; k < 3; k++) p[j][k] = (1 - a) * p0[k] + a * p1[k];
    }
  }
}

void ct_bvh_global(const ct_bvh* b, double t, ct_bvh_interp interp, double R[][9], double p[][3]) {
  ct_bvh_local(b, t, interp, R, p);
  // parents come first: compose in file order
  for (int j = 0; j < b->njoint; j++) {
    int pa = b->joint[j].parent;
    if (pa < 0) continue;
    double q[3];
    for (int i = 0; i < 3; i++)
      q[i] = p[pa][i] + R[pa][3 * i] * p[j][0] + R[pa][3 * i + 1] * p[j][1] +
             R[pa][3 * i + 2] * p[j][2];
    memcpy(p[j], q, sizeof(q));
    ctu_mat3_mul(R[j], R[pa], R[j]);
  }
}
