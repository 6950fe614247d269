// ct_bvhskel_geom.c: a clip's geometry for the skeleton detection (ct_bvhskel_int.h): the
// world positions of every joint and End Site at up to CT_SK_SAMPLES frames spread over the
// clip, each bone's length measured on them (so position channels that move a joint count),
// a point's world position from a pose (ct_bvhskel_point),
// the longest chain below each joint and the tree's diameter.
#include "ct_bvhskel_int.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ct/math/ct_mat3.h"

void ct_sk_world(const ct_bvh* b, int f, double R[][9], double p[][3]) {
  ct_bvh_global(b, f * b->frame_time, CT_BVH_LINEAR, R, p);
}

const double* ct_sk_pos(const ct_sk_geom* g, int s, int pt) {
  return g->pos + ((size_t)s * (size_t)g->np + (size_t)pt) * 3;
}

int ct_sk_parent_pt(const ct_sk_geom* g, int pt) {
  return pt >= g->nj ? pt - g->nj : g->b->joint[pt].parent;
}

int ct_sk_in_subtree(const ct_sk_geom* g, int pt, int top) {
  for (int j = pt; j >= 0; j = ct_sk_parent_pt(g, j))
    if (j == top) return 1;
  return 0;
}

int ct_sk_nca(const ct_sk_geom* g, int a, int b) {
  for (int j = a; j >= 0; j = g->b->joint[j].parent)
    if (ct_sk_in_subtree(g, b, j)) return j;
  return -1;
}

// the bone lengths (mean over the samples), then the longest chains below each joint (the
// joints come parents first, so children are done walking backwards) and the diameter
static void lengths(ct_sk_geom* g) {
  double top2[CT_BVH_MAX_JOINTS][2];
  for (int k = 0; k < g->np; k++) {
    int pa = ct_sk_parent_pt(g, k);
    g->len[k] = 0;
    if (!g->has_pt[k] || pa < 0) continue;
    for (int s = 0; s < g->ns; s++) {
      double d[3];
      const double *a = ct_sk_pos(g, s, k), *c = ct_sk_pos(g, s, pa);
      for (int i = 0; i < 3; i++) d[i] = a[i] - c[i];
      g->len[k] += ctu_vec3_norm(d) / g->ns;
    }
  }
  for (int j = 0; j < g->nj; j++) {
    g->reach[j] = 0;
    g->deep[j] = -1;
    top2[j][0] = top2[j][1] = 0;
  }
  for (int k = g->np - 1; k >= 0; k--) {
    int pa = ct_sk_parent_pt(g, k);
    double r;
    if (!g->has_pt[k] || pa < 0) continue;
    r = g->len[k] + (k < g->nj ? g->reach[k] : 0);
    if (g->deep[pa] < 0 || r > g->reach[pa]) {
      g->reach[pa] = r;
      g->deep[pa] = k;
    }
    if (r > top2[pa][0]) {
      top2[pa][1] = top2[pa][0];
      top2[pa][0] = r;
    } else if (r > top2[pa][1]) {
      top2[pa][1] = r;
    }
  }
  g->diameter = 0;
  for (int j = 0; j < g->nj; j++)
    if (top2[j][0] + top2[j][1] > g->diameter) g->diameter = top2[j][0] + top2[j][1];
}

ct_status ct_sk_geom_init(ct_sk_geom* g, const ct_bvh* b) {
  double(*R)[9] = NULL;
  double(*p)[3] = NULL;
  memset(g, 0, sizeof(*g));
  g->b = b;
  g->nj = b->njoint;
  g->np = 2 * b->njoint;
  g->ns = b->nframe < CT_SK_SAMPLES ? b->nframe : CT_SK_SAMPLES;
  for (int s = 0; s < g->ns; s++)
    g->frame[s] = g->ns > 1 ? (int)((long long)s * (b->nframe - 1) / (g->ns - 1)) : 0;
  for (int j = 0; j < g->nj; j++) {
    g->has_pt[j] = 1;
    g->has_pt[g->nj + j] = b->joint[j].has_end;
  }
  g->pos = (double*)calloc((size_t)g->ns * (size_t)g->np * 3, sizeof(double));
  R = (double(*)[9])malloc(sizeof(double[9]) * (size_t)g->nj);
  p = (double(*)[3])malloc(sizeof(double[3]) * (size_t)g->nj);
  if (!g->pos || !R || !p) {
    free(R);
    free(p);
    ct_sk_geom_free(g);
    return CT_ERR_NOMEM;
  }
  for (int s = 0; s < g->ns; s++) {
    ct_sk_world(b, g->frame[s], R, p);
    for (int j = 0; j < g->nj; j++) {
      memcpy(g->pos + ((size_t)s * (size_t)g->np + (size_t)j) * 3, p[j], sizeof(p[j]));
      if (b->joint[j].has_end) {
        double* e = g->pos + ((size_t)s * (size_t)g->np + (size_t)(g->nj + j)) * 3;
        ctu_mat3_mul_v(e, R[j], b->joint[j].end);
        for (int i = 0; i < 3; i++) e[i] += p[j][i];
      }
    }
  }
  free(R);
  free(p);
  lengths(g);
  return CT_OK;
}

void ct_sk_geom_free(ct_sk_geom* g) {
  free(g->pos);
  g->pos = NULL;
}

void ct_bvhskel_point(const ct_bvh* b, ct_bvhpoint pt, const double R[][9], const double p[][3],
                      double out[3]) {
  const double* e = b->joint[pt.joint].end;
  for (int i = 0; i < 3; i++)
    out[i] = p[pt.joint][i] + (pt.end ? R[pt.joint][3 * i] * e[0] + R[pt.joint][3 * i + 1] * e[1] +
                                            R[pt.joint][3 * i + 2] * e[2]
                                      : 0);
}
