// The wearers list's logic over the rows of GET /api/v1/wearers (docs/api.md): what flags a
// wearer, the server's sort keys, the filter. Pure.
//
// Why the week and not today: a row carries today's partial walking, the mean of the last 7
// days' valid days (week_walking_s) and the wearer's own baseline (the 7 days before:
// baseline_walking_s), not today's walking by hour; today at 10:00 is always "below" a whole
// day's baseline, so a fall is judged on the week against the baseline, and today's minutes are
// shown beside it.

// A fall: the week's mean below half of the baseline, when the baseline is at least 10 min a day
// (below that a halving is noise).
export const FELL_RATIO = 0.5;
export const FELL_MIN_BASELINE_S = 600;
// At the hub, a link state older than this (the home's last status) is not believed.
export const STALE_STATUS_S = 120;

// Why a wearer needs a look: [] or some of 'link down', 'no news', 'walking fell'.
export function flags(w) {
  const out = [];
  if (w.status_age_s !== null && w.status_age_s !== undefined && w.status_age_s > STALE_STATUS_S) out.push('no news');
  else if (w.link && w.link !== 'up') out.push('link down');
  if (fell(w)) out.push('walking fell');
  return out;
}

export function fell(w) {
  return typeof w.week_vs_baseline === 'number' && (w.baseline_walking_s ?? 0) >= FELL_MIN_BASELINE_S
    && w.week_vs_baseline < FELL_RATIO;
}

// The columns the server sorts (GET /wearers?sort=): the view's column key -> the server's key.
export const SERVER_SORT = {
  name: 'name', last_sample: 'last_sample', walking_today: 'walking_today',
  week: 'week_vs_baseline', invalid_days: 'invalid_days',
};

// The `sort` parameter for a column and a direction ('asc' | 'desc').
export function sortParam(key, dir) {
  const k = SERVER_SORT[key] ?? 'name';
  return dir === 'desc' ? `-${k}` : k;
}

// Whether a row passes the filter: `text` in its name, id or group (any case) and, with
// onlyFlagged, a flag.
export function matches(w, text, onlyFlagged = false) {
  const q = (text ?? '').trim().toLowerCase();
  return (!q || [w.name, w.id, w.group].some((s) => String(s ?? '').toLowerCase().includes(q)))
    && (!onlyFlagged || flags(w).length > 0);
}

// The week against the baseline as a signed percentage (-40 for 0.6), or null.
export function changePercent(ratio) {
  return typeof ratio === 'number' && Number.isFinite(ratio) ? Math.round((ratio - 1) * 100) : null;
}

// The last 7 days as bars: [{date, walking_s, valid, h}] with h in 0..1 against the largest day
// (and the baseline, so a flat low week does not fill the bars).
export function weekBars(w) {
  const days = Array.isArray(w.last_7d) ? w.last_7d : [];
  const top = Math.max(w.baseline_walking_s ?? 0, ...days.map((d) => d.walking_s ?? 0), 1);
  return days.map((d) => ({ date: d.date, walking_s: d.walking_s, valid: !!d.valid, h: (d.walking_s ?? 0) / top }));
}
