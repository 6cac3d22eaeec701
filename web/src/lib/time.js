// Wall-clock arithmetic in a named IANA time zone (the wearer's, not the browser's). Pure: every
// function takes the instant as seconds since the Unix epoch (t_s, UTC) and the zone name, and
// uses only Intl (full ICU in browsers and in node).

const formatters = new Map();

// One cached Intl formatter per zone giving the wall-clock parts (24-hour clock).
function partsFormatter(tz) {
  let f = formatters.get(tz);
  if (!f) {
    f = new Intl.DateTimeFormat('en-US', {
      timeZone: tz, hourCycle: 'h23', year: 'numeric', month: '2-digit', day: '2-digit',
      hour: '2-digit', minute: '2-digit', second: '2-digit',
    });
    formatters.set(tz, f);
  }
  return f;
}

// The wall clock of instant t_s in tz: {year, month (1..12), day, hour, minute, second}.
export function wallClock(t_s, tz) {
  const out = {};
  for (const p of partsFormatter(tz).formatToParts(new Date(Math.floor(t_s) * 1000))) {
    if (p.type !== 'literal') out[p.type] = Number(p.value);
  }
  return out;
}

// Minutes east of UTC in tz at instant t_s (Europe/Berlin in winter: 60).
export function zoneOffsetMin(t_s, tz) {
  const w = wallClock(t_s, tz);
  const asUtc = Date.UTC(w.year, w.month - 1, w.day, w.hour, w.minute, w.second) / 1000;
  return Math.round((asUtc - Math.floor(t_s)) / 60);
}

const pad = (n, width = 2) => String(n).padStart(width, '0');

// "YYYY-MM-DD": the wearer's local calendar date at t_s.
export function localDate(t_s, tz) {
  const w = wallClock(t_s, tz);
  return `${pad(w.year, 4)}-${pad(w.month)}-${pad(w.day)}`;
}

// "HH:MM" or, with seconds, "HH:MM:SS" on the wearer's wall clock.
export function localTime(t_s, tz, { seconds = false } = {}) {
  const w = wallClock(t_s, tz);
  return seconds ? `${pad(w.hour)}:${pad(w.minute)}:${pad(w.second)}` : `${pad(w.hour)}:${pad(w.minute)}`;
}

// "+01:00" style offset of tz at t_s.
export function offsetLabel(t_s, tz) {
  const m = zoneOffsetMin(t_s, tz);
  const sign = m < 0 ? '-' : '+';
  const a = Math.abs(m);
  return `${sign}${pad(Math.floor(a / 60))}:${pad(a % 60)}`;
}

// What the page writes beside every time: "Europe/Berlin, UTC+01:00".
export function zoneLabel(t_s, tz) {
  return `${tz}, UTC${offsetLabel(t_s, tz)}`;
}

// ISO-8601 with the zone's offset, e.g. "2026-12-16T08:00:00+01:00" (the API accepts it).
export function isoInZone(t_s, tz) {
  return `${localDate(t_s, tz)}T${localTime(t_s, tz, { seconds: true })}${offsetLabel(t_s, tz)}`;
}

// Parses "YYYY-MM-DD" into {y, m, d}; null when it is not such a date.
export function parseDate(date) {
  const m = /^(\d{4})-(\d{2})-(\d{2})$/.exec(date);
  if (!m) return null;
  const [y, mo, d] = [Number(m[1]), Number(m[2]), Number(m[3])];
  const check = new Date(Date.UTC(y, mo - 1, d));
  if (check.getUTCFullYear() !== y || check.getUTCMonth() !== mo - 1 || check.getUTCDate() !== d) return null;
  return { y, m: mo, d };
}

// The calendar date n days after (n < 0: before) "YYYY-MM-DD".
export function addDays(date, n) {
  const p = parseDate(date);
  if (!p) throw new RangeError(`not a date: ${date}`);
  const t = new Date(Date.UTC(p.y, p.m - 1, p.d + n));
  return `${pad(t.getUTCFullYear(), 4)}-${pad(t.getUTCMonth() + 1)}-${pad(t.getUTCDate())}`;
}

// Every date from `from` to `to`, both included, oldest first.
export function dateRange(from, to) {
  const out = [];
  for (let d = from; d <= to; d = addDays(d, 1)) out.push(d);
  return out;
}

// The first instant (t_s, whole seconds) of the local date in tz. Where midnight does not exist
// (a DST jump at 00:00) it is the first second that has that date.
export function startOfDay(date, tz) {
  const p = parseDate(date);
  if (!p) throw new RangeError(`not a date: ${date}`);
  const wallAsUtc = Date.UTC(p.y, p.m - 1, p.d) / 1000;
  let t = wallAsUtc - zoneOffsetMin(wallAsUtc, tz) * 60;
  t = wallAsUtc - zoneOffsetMin(t, tz) * 60;
  if (localDate(t, tz) === date && localDate(t - 1, tz) !== date) return t;
  // Midnight skipped or the offset changed near it: search the first second of `date`.
  let lo = wallAsUtc - 15 * 3600, hi = wallAsUtc + 15 * 3600;  // lo before the date, hi inside it
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (localDate(mid, tz) >= date) hi = mid; else lo = mid;
  }
  return hi;
}

// [start_t_s, end_t_s) of the local date in tz: 23, 24 or 25 hours long.
export function dayBounds(date, tz) {
  return [startOfDay(date, tz), startOfDay(addDays(date, 1), tz)];
}

// Whether tz is a zone this browser knows.
export function isKnownZone(tz) {
  try { partsFormatter(tz); return true; } catch { return false; }
}
