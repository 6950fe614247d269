// render_events.c: the event choice of `ct render`: which frames of the replay the stills
// (the first right heel strike and toe-off after T_MIN_S) and the foot picture (a flat stance
// frame) show. docs/render.md, "What the images show".
//
// TO BE REPLACED by the walk layer's gait-events module (issue 10: one home for the gait-event
// rule, used by the metrics, the renderer and the figures). Until then this file is the only
// home of the renderer's own rule, MIN_CONTACT_S below; nothing else in `ct render` may
// decide what a heel strike or a toe-off is.
#include <math.h>

#include "render.h"

// A heel strike must start a contact, a toe-off end one, that lasts at least MIN_CONTACT_S:
// a longer (caricatured) leg may brush the floor with its toe in mid-swing for a few frames,
// which is a contact event but neither a heel strike nor a toe-off.
#define MIN_CONTACT_S 0.1

// The stills and the foot picture look for their frames from T_MIN_S on, s (render.json's
// t_min).
#define T_MIN_S 0.5

// the lowest of the right foot's four points of one structure, m
static double right_lowest(const ct_walk_frame* fr, int body) {
  double z = fr->pz[body][0][0];
  for (int p = 1; p < 4; p++)
    if (fr->pz[body][0][p] < z) z = fr->pz[body][0][p];
  return z;
}

// the right foot in contact in frame k: its automaton is INVERSE (automaton != 0), or the
// coach's lowest right point is at most h above the floor
static int in_contact(const render_recorder* rec, int k, int automaton, double h) {
  if (automaton) return rec->frames[k].state[0] == CT_LEG_INVERSE;
  return right_lowest(&rec->frames[k], CT_BODY_COACH) <= h;
}

// first frame k at t >= t_min where the contact starts (heel strike) or ends (toe-off);
// the contact must cover n frames from k on (heel strike) or before k (toe-off); -1 if none
static int contact_event(const render_recorder* rec, int kind, int automaton, double h,
                         double t_min, int n) {
  for (int k = 1; k < rec->count; k++) {
    int before = in_contact(rec, k - 1, automaton, h), now = in_contact(rec, k, automaton, h);
    int lasts = 1;
    if (rec->frames[k].t < t_min) continue;
    if (kind == RENDER_HEEL_STRIKE && !(!before && now)) continue;
    if (kind == RENDER_TOE_OFF && !(before && !now)) continue;
    for (int j = 1; j < n && lasts; j++) {
      int i = kind == RENDER_HEEL_STRIKE ? k + j : k - 1 - j;
      if (i >= 0 && i < rec->count) lasts = in_contact(rec, i, automaton, h);
    }
    if (lasts) return k;
  }
  return -1;
}

// the still of an event: the mode's own events (automaton, else the coach's lowest point),
// then the other kind; first at t >= T_MIN_S with a lasting contact, then at any time, then
// with any contact; at worst the middle frame
render_pick render_pick_event(const render_recorder* rec, int kind, int automaton, double h,
                              double fps) {
  static const char* const auto_name[2] = {"right leg automaton DIRECT -> INVERSE",
                                           "right leg automaton INVERSE -> DIRECT"};
  static const char* const low_name[2] = {
      "coach's right lowest point goes below metrics.contact_height",
      "coach's right lowest point goes above metrics.contact_height"};
  int n = (int)ceil(MIN_CONTACT_S * fps - 1e-9);
  render_pick p;
  p.t_min = T_MIN_S;
  p.min_contact_s = MIN_CONTACT_S;
  if (n < 1) n = 1;
  for (int pass = 0; pass < 4; pass++) {
    double tm = pass % 2 == 0 ? T_MIN_S : -1.0;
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

// the right foot of the trainee touching the floor (lowest point at most h high) and flattest
// on it (smallest highest point of the four), after T_MIN_S; relaxed to any time, then to any
// height when no frame qualifies
int render_pick_stance(const render_recorder* rec, double h) {
  int best = -1;
  double best_z = 0;
  for (int pass = 0; pass < 3 && best < 0; pass++)
    for (int k = 0; k < rec->count; k++) {
      const ct_walk_frame* fr = &rec->frames[k];
      double z = -1e300;
      if (pass == 0 && fr->t < T_MIN_S) continue;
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
