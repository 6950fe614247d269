// test_bvhground.c: the ground fitted under a clip (ct_bvhcoach_def.ground, coach.bvh_ground
// "fit"): the CMU walk 02_01, whose capture floor rises along the walk, gets the tilt the clip's
// own toe joints show, measured here from the reader's forward kinematics alone (the lowest toe
// joint of each 0.25 s against the distance walked, a least-squares slope); the axis reading
// keeps the file's up; a clip without enough stance frames keeps it too.
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ct/math/ct_mat3.h"
#include "ct/motion/ct_bvh.h"
#include "ct/motion/ct_bvhcoach.h"
#include "ct_test.h"

#define CLIP CT_SOURCE_DIR "/../shared/data/mocap/cmu_02_01_walk_mb.bvh"

// the slope (deg) of the lowest toe joint's height (file Y) against the distance walked (the
// file's horizontal plane), over windows of w frames
static double toe_slope_deg(const ct_bvh* b, int ltoe, int rtoe, int w) {
  static double R[CT_BVH_MAX_JOINTS][9], p[CT_BVH_MAX_JOINTS][3];
  double sx = 0, sy = 0, sxx = 0, sxy = 0, x0 = 0, z0 = 0;
  int n = 0;
  for (int f0 = 0; f0 + w <= b->nframe; f0 += w) {
    double low = INFINITY, x = 0, z = 0;
    for (int f = f0; f < f0 + w; f++) {
      ct_bvh_global(b, f * b->frame_time, CT_BVH_LINEAR, R, p);
      low = fmin(low, fmin(p[ltoe][1], p[rtoe][1]));
      x += 0.5 * (p[ltoe][0] + p[rtoe][0]) / w;
      z += 0.5 * (p[ltoe][2] + p[rtoe][2]) / w;
    }
    if (n == 0) x0 = x, z0 = z;
    {
      double d = hypot(x - x0, z - z0);
      sx += d, sy += low, sxx += d * d, sxy += d * low;
    }
    n++;
  }
  return atan((n * sxy - sx * sy) / (n * sxx - sx * sx)) * 180 / 3.14159265358979323846;
}

int main(void) {
  static ct_bvh b;
  static ct_bvhcoach axis, fit;
  char err[1024] = "";
  ct_bvhcoach_def d = ct_default_bvhcoach_def();
  CT_CHECK(ct_bvh_load(&b, CLIP, err, (int)sizeof(err)) == CT_OK);
  if (!b.data) return ct_test_finish("test_bvhground");
  CT_CHECK(ct_bvhcoach_init(&axis, &b, &d, err, (int)sizeof(err)) == CT_OK);
  d.ground = CT_BVHCOACH_GROUND_FIT;
  CT_CHECK(ct_bvhcoach_init(&fit, &b, &d, err, (int)sizeof(err)) == CT_OK);
  {
    double slope = toe_slope_deg(&b, ct_bvh_find(&b, "LeftToeBase"), ct_bvh_find(&b, "RightToeBase"), 30);
    printf("02_01: the toe joints' floor rises %.3f deg along the walk; the fitted ground %.3f deg\n",
           slope, fit.ground_tilt_deg);
    CT_CHECK(slope > 0.5);  // the clip's floor is not level in the file
    CT_CHECK_NEAR(fit.ground_tilt_deg, slope, 0.3);
    // tilted forward-up: the ground's up leans back against the walking direction
    CT_CHECK(fit.up[2] < 0 && fabs(fit.up[0]) < fabs(fit.up[2]));
  }
  CT_CHECK(axis.ground_tilt_deg == 0);
  CT_CHECK(axis.up[1] == 1 && axis.up[0] == 0 && axis.up[2] == 0);  // +Y, the file's axis
  // the world's z is the ground's up
  CT_CHECK_NEAR(fit.world[6] * fit.up[0] + fit.world[7] * fit.up[1] + fit.world[8] * fit.up[2], 1, 1e-12);
  // two frames: no stance to fit, the axis kept
  {
    static ct_bvh s;
    static ct_bvhcoach c;
    s = b;
    s.nframe = 3;
    CT_CHECK(ct_bvhcoach_init(&c, &s, &d, err, (int)sizeof(err)) == CT_OK);
    CT_CHECK(c.ground_tilt_deg == 0 && c.up[1] == 1);
  }
  ct_bvh_free(&b);
  return ct_test_finish("test_bvhground");
}
