// The day's timeline: episodes and link gaps of the API (times in t_s, seconds since the epoch,
// UTC) cut to one local day and turned into drawable segments. Pure.
//
// Contract of the output: segments are sorted by start, never overlap, and lie inside
// [day_start, min(day_end, now)); a link gap is always its own segment ('gap'), never part of an
// episode's colour, even when the gap lies inside an episode.

export const STATES = ['walking', 'standing', 'off_feet'];

// Sorted, merged copy of [start, end) intervals.
function merged(intervals) {
  const s = intervals.filter((g) => g.end > g.start).sort((a, b) => a.start - b.start);
  const out = [];
  for (const g of s) {
    const last = out[out.length - 1];
    if (last && g.start <= last.end) last.end = Math.max(last.end, g.end);
    else out.push({ start: g.start, end: g.end });
  }
  return out;
}

// [start, end) minus the sorted, merged holes: the pieces left.
function subtract(start, end, holes) {
  const out = [];
  let at = start;
  for (const h of holes) {
    if (h.end <= at) continue;
    if (h.start >= end) break;
    if (h.start > at) out.push({ start: at, end: h.start });
    at = Math.max(at, h.end);
  }
  if (at < end) out.push({ start: at, end });
  return out;
}

// How far past its last sample (the API's end) the episode in progress is drawn growing: the page
// reloads every 5 s; a longer silence is a link problem, and is not drawn as activity.
export const GROW_MAX_S = 15;

// The end the page draws for an episode: the episode in progress grows to `now_s` while its last
// sample is recent, a closed one (or a silent one) ends where the API says.
export function drawnEnd(ep, now_s) {
  return ep.in_progress && now_s - ep.end_t_s <= GROW_MAX_S ? Math.max(ep.end_t_s, now_s) : ep.end_t_s;
}

// Segments of the day [day_start_t_s, day_end_t_s) up to now_s:
// {kind: 'walking'|'standing'|'off_feet'|'gap', start, end, episode (the API object, or null)}.
export function daySegments(episodes, gaps, day_start_t_s, day_end_t_s, now_s) {
  const horizon = Math.min(day_end_t_s, now_s);
  const clip = (a, b) => ({ start: Math.max(a, day_start_t_s), end: Math.min(b, horizon) });
  const holes = merged(gaps.map((g) => clip(g.start_t_s, g.end_t_s)));
  const segs = holes.map((h) => ({ kind: 'gap', start: h.start, end: h.end, episode: null }));
  const eps = [...episodes].sort((a, b) => a.start_t_s - b.start_t_s);
  let covered_until = day_start_t_s;  // episodes never overlap on the page: a later one starts after
  for (const ep of eps) {
    const c = clip(Math.max(ep.start_t_s, covered_until), drawnEnd(ep, now_s));
    if (c.end <= c.start) continue;
    covered_until = c.end;
    for (const piece of subtract(c.start, c.end, holes)) {
      segs.push({ kind: ep.state, start: piece.start, end: piece.end, episode: ep });
    }
  }
  return segs.sort((a, b) => a.start - b.start);
}

// What the drawn segments add up to: seconds per state and of gaps, walking bouts that start in
// the day, and steps, each episode's steps counted in proportion to its covered time drawn in the
// day (as the daily summary does, docs/episodes.md).
export function dayTotals(segments, day_start_t_s, day_end_t_s) {
  const t = { walking_s: 0, standing_s: 0, off_feet_s: 0, gap_s: 0, walking_bouts: 0, steps: 0 };
  const drawnByEpisode = new Map();
  for (const s of segments) {
    const d = s.end - s.start;
    t[`${s.kind}_s`] += d;
    if (s.episode) drawnByEpisode.set(s.episode, (drawnByEpisode.get(s.episode) ?? 0) + d);
  }
  let steps = 0;
  for (const [ep, drawn] of drawnByEpisode) {
    if (ep.state === 'walking' && ep.start_t_s >= day_start_t_s && ep.start_t_s < day_end_t_s) t.walking_bouts += 1;
    const covered = Math.max(0, (ep.end_t_s - ep.start_t_s) - (ep.gap_s ?? 0));
    if (ep.steps > 0) steps += covered > 0 ? ep.steps * Math.min(1, drawn / covered) : ep.steps;
  }
  t.steps = Math.round(steps);
  t.coverage_s = t.walking_s + t.standing_s + t.off_feet_s;
  return t;
}

// Position (0..1) of t_s across the day, for drawing.
export function dayFraction(t_s, day_start_t_s, day_end_t_s) {
  return (t_s - day_start_t_s) / (day_end_t_s - day_start_t_s);
}

// The segments that overlap [from_t_s, to_t_s), cut to it (for drawing a part of the day; the
// day's totals come from the uncut segments).
export function clipSegments(segments, from_t_s, to_t_s) {
  return segments.filter((s) => s.end > from_t_s && s.start < to_t_s)
    .map((s) => ({ ...s, start: Math.max(s.start, from_t_s), end: Math.min(s.end, to_t_s) }));
}
