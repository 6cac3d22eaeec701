// The wearers list's logic: what flags a wearer, sorting and filtering. Pure.

// Today's walking so far against the wearer's own last 7 days at the same hour of the day:
// expected_min is the mean, over those of the 7 days that are valid, of the walking minutes of the
// hours before `hour_now` (walking_min_by_hour); today_min the same for today. null when no day of
// the 7 is valid.
export function walkingAgainstWeek(today, last7, hour_now) {
  const upTo = (d) => (d.walking_min_by_hour ?? []).slice(0, hour_now).reduce((a, b) => a + (b || 0), 0)
    + ((d.walking_min_by_hour ?? [])[hour_now] || 0);
  const valid = last7.filter((d) => d.valid);
  const today_min = today ? (today.walking_s ?? 0) / 60 : 0;
  if (valid.length === 0) return { today_min, expected_min: null, ratio: null };
  const expected_min = valid.reduce((a, d) => a + upTo(d), 0) / valid.length;
  return { today_min, expected_min, ratio: expected_min > 0 ? today_min / expected_min : null };
}

// A wearer needs a look: link down, or walking below half of the usual (when at least 10 min were
// usual by now).
export function flags(w) {
  const out = [];
  if (w.link && w.link !== 'up') out.push('link down');
  const c = w.walking;
  if (c && c.expected_min >= 10 && c.ratio !== null && c.ratio < 0.5) out.push('walking fell');
  return out;
}

const KEYS = {
  name: (w) => (w.name ?? '').toLowerCase(),
  state: (w) => w.state ?? '',
  last_sample: (w) => w.last_sample_t_s ?? -Infinity,
  link: (w) => (w.link === 'up' ? 1 : 0),
  walking: (w) => w.walking?.today_min ?? -Infinity,
  flags: (w) => flags(w).length,
};
export const SORT_KEYS = Object.keys(KEYS);

// A sorted copy; dir 'asc' or 'desc'; ties keep name order.
export function sortWearers(list, key, dir = 'asc') {
  const k = KEYS[key] ?? KEYS.name;
  const sign = dir === 'desc' ? -1 : 1;
  return [...list].sort((a, b) => {
    const ka = k(a), kb = k(b);
    if (ka < kb) return -sign;
    if (ka > kb) return sign;
    return KEYS.name(a) < KEYS.name(b) ? -1 : KEYS.name(a) > KEYS.name(b) ? 1 : 0;
  });
}

// Wearers whose name, id or group contains `text` (any case) and, with onlyFlagged, that have a flag.
export function filterWearers(list, text, onlyFlagged = false) {
  const q = (text ?? '').trim().toLowerCase();
  return list.filter((w) => (!q || [w.name, w.id, w.group].some((s) => String(s ?? '').toLowerCase().includes(q)))
    && (!onlyFlagged || flags(w).length > 0));
}
