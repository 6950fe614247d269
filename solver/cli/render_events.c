// render_events.c: the event choice of `ct render`: which frames of the replay the stills
// (a right heel strike and a right toe-off) and the foot picture (a flat stance frame) show.
// docs/render.md, "What the images show".
//
// What a heel strike, a toe-off or a stance is, is not decided here: it is the walk layer's
// gait-event rule (ct_gaitevents.h), its frame rule, the one the metrics use, on the lowest of
// a foot's four points with the run's metrics.contact_height h: a heel strike is a touchdown
// (the first frame of a stance), a toe-off a lift-off (the first frame, from the stance's
// lowest one on, more than h above its minimum), a stance the rule's (frames at or below h,
// short lifts merged, short touches dropped). What this file adds is render-specific: which
// of the run's events a still shows.
//   - The right foot (the near one in the side views) of the trainee (the solid body; the
//     metrics' events are the trainee's, matched to the coach's), in every mode.
//   - The first such event at t >= T_MIN_S, past the run's start-up, of a stance that lasts
//     at least STANCE_SHARE of the longest of the candidates (not a toe brushing the floor).
//   - When the trainee has none there: the coach's right foot from T_MIN_S on, then the
//     trainee's and the coach's at any time, at last the middle frame (render.json says which).
#include "ct/walk/ct_gaitevents.h"
#include "render.h"

// The stills and the foot picture look for their frames from T_MIN_S on, s (render.json's
// t_min): the first half second is the run's start-up (the trainee placed on the coach).
#define T_MIN_S 0.5

// A still shows an event of a stance that lasts at least STANCE_SHARE of the longest stance
// among the candidates (render.json's stance_share). The rule keeps every stance of
// CT_GAIT_MIN_STANCE_S or more, and a longer (caricatured) leg brushes the floor with its toe
// in mid-swing for about that long (5 frames at 100 fps in the default experiment, against
// some 56 for a stance): a stance of the rule, with its touchdown and lift-off, but not the
// heel strike and toe-off that the stills are meant to show. This is a choice among the
// rule's events, not a second rule: every event shown is an event of the metrics' rule.
#define STANCE_SHARE 0.5

// the lowest of the right foot's four points of one structure, m
static double right_lowest(const ct_walk_frame* fr, int body) {
  double z = fr->pz[body][0][0];
  for (int p = 1; p < 4; p++)
    if (fr->pz[body][0][p] < z) z = fr->pz[body][0][p];
  return z;
}

// the right foot of one structure over the replay's frames: the series the frame rule reads
typedef struct right_foot_ {
  const render_recorder* rec;
  int body;
} right_foot;

static double right_foot_z(const void* ctx, int k) {
  const right_foot* f = (const right_foot*)ctx;
  return right_lowest(&f->rec->frames[k], f->body);
}

static ct_gait_frames right_foot_frames(const right_foot* f, double fps) {
  ct_gait_frames s;
  s.z = right_foot_z;
  s.ctx = f;
  s.n = f->rec->count;
  s.dt = 1.0 / fps;
  return s;
}

// the event frame of a stance: its touchdown (kind RENDER_HEEL_STRIKE) or lift-off (-1: none)
static int event_of(const ct_gait_frame_stance* st, int kind) {
  return kind == RENDER_HEEL_STRIKE ? st->touchdown : st->liftoff;
}

// the still's stance among a foot's stances st (n): of those whose event is at t >= t_min,
// the one with the earliest event among those lasting at least STANCE_SHARE of the longest of
// them; its index in st, -1 if none
static int still_stance(const render_recorder* rec, const ct_gait_frame_stance* st, int n,
                       int kind, double t_min) {
  int longest = 0, best = -1;
  for (int pass = 0; pass < 2; pass++)
    for (int i = 0; i < n; i++) {
      int k = event_of(&st[i], kind), len = st[i].end - st[i].start;
      if (k < 0 || rec->frames[k].t < t_min) continue;
      if (pass == 0 && len > longest) longest = len;
      if (pass == 1 && len >= STANCE_SHARE * longest &&
          (best < 0 || k < event_of(&st[best], kind)))
        best = i;
    }
  return best;
}

// the still of an event: the trainee's right foot from T_MIN_S on, then the coach's; then
// both at any time; at worst the middle frame
render_pick render_pick_event(const render_recorder* rec, int kind, double h, double fps) {
  static const char* const names[2][2] = {
      {"trainee's right foot touchdown (gait events: first frame of a stance)",
       "trainee's right foot lift-off (gait events: more than contact_height above the "
       "stance's minimum)"},
      {"coach's right foot touchdown (gait events: first frame of a stance)",
       "coach's right foot lift-off (gait events: more than contact_height above the "
       "stance's minimum)"}};
  ct_gait_frame_stance st[2][CT_GAIT_MAX_EVENTS];
  int np[2];
  render_pick p;
  p.t_min = T_MIN_S;
  p.contact_height = h;
  p.min_stance_s = CT_GAIT_MIN_STANCE_S;
  p.min_swing_s = CT_GAIT_MIN_SWING_S;
  p.stance_share = STANCE_SHARE;
  for (int b = 0; b < 2; b++) {
    right_foot f = {rec, b};
    ct_gait_frames s = right_foot_frames(&f, fps);
    np[b] = ct_gait_frame_events(&s, h, st[b]);
  }
  for (int pass = 0; pass < 4; pass++) {
    int b = pass % 2 == 0 ? CT_BODY_TRAINEE : CT_BODY_COACH;
    int i = still_stance(rec, st[b], np[b], kind, pass < 2 ? T_MIN_S : -1.0);
    if (i >= 0) {
      p.frame = event_of(&st[b][i], kind);
      p.body = b;
      p.after_min = pass < 2;
      p.gait_event = 1;
      p.stance_s = (st[b][i].end - st[b][i].start) / fps;
      p.event = names[b][kind];
      return p;
    }
  }
  p.frame = rec->count / 2;
  p.body = -1;
  p.event = "no gait event of the right foot in the run: its middle frame";
  p.after_min = p.gait_event = 0;
  p.stance_s = 0;
  return p;
}

// the trainee's right foot in a stance of the rule and touching the floor (lowest point at
// most h high) and flattest on it (smallest highest point of the four), after T_MIN_S;
// relaxed to any time, then to any frame when no frame qualifies
int render_pick_stance(const render_recorder* rec, double h, double fps) {
  int st[CT_GAIT_MAX_EVENTS], en[CT_GAIT_MAX_EVENTS], np, best = -1;
  double best_z = 0;
  right_foot f = {rec, CT_BODY_TRAINEE};
  ct_gait_frames s = right_foot_frames(&f, fps);
  np = ct_gait_frame_stances(&s, h, st, en);
  for (int pass = 0; pass < 3 && best < 0; pass++)
    for (int i = 0; i < (pass < 2 ? np : 1); i++)
      for (int k = pass < 2 ? st[i] : 0; k < (pass < 2 ? en[i] : rec->count); k++) {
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
