#include "ct/kin/ct_coach.h"

ct_status ct_coach_sample(const ct_coach* coach, double t, mjtNum* qpos) {
  if (!coach || !coach->sample || !qpos || !(t >= 0)) return CT_ERR_ARG;
  return coach->sample(coach, t, qpos);
}
