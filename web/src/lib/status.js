// The link and classifier status (REST /wearers/{id}/status and the stream's
// `status` message) in one flat shape for the page. Pure; tolerant of absent fields (null).

const num = (x) => (typeof x === 'number' && Number.isFinite(x) ? x : null);

// REST (docs/api.md): {link: {state, source, counters: {...}}, method, lag_s, max_lag_s, current: {state,
// probability, t_s}, episode_in_progress, uptime_s, version}. Stream: {type: "status", link:
// "up"|"down"|"connecting"|"stopped", counters, state, last_sample_t_s, lag_s}.
export function flatStatus(s) {
  if (!s || typeof s !== 'object') return null;
  const link = typeof s.link === 'object' && s.link ? s.link : {};
  const counters = s.counters ?? link.counters ?? {};
  const current = s.current ?? {};
  const linkState = typeof s.link === 'string' ? s.link : (link.state ?? null);
  return {
    link_state: linkState,
    link_up: linkState === null ? null : linkState === 'up',
    source: link.source ?? null,
    last_error: link.last_error || null,
    frames: num(counters.frames),
    crc_errors: num(counters.crc_errors),
    lost_samples: num(counters.lost_samples),
    link_downs: num(counters.link_downs),
    gaps: num(counters.gaps),
    last_sample_t_s: num(s.last_sample_t_s ?? current.t_s),
    state: typeof s.state === 'string' ? s.state : (current.state ?? null),
    probability: num(current.probability),
    method: s.method ?? null,
    lag_s: num(s.lag_s),
    max_lag_s: num(s.max_lag_s),
    episode: s.episode_in_progress ?? null,
    uptime_s: num(s.uptime_s),
    version: s.version ?? null,
  };
}

// How far the live state lags the insole, for reading: the usual lag, and the longest (the step
// veto holding a short pause between two walks, docs/api.md) when it is longer. `seconds`
// formats a number of seconds.
export function lagText(st, seconds) {
  if (!st || st.lag_s === null || st.lag_s === undefined) return seconds(null);
  const usual = seconds(st.lag_s);
  return st.max_lag_s > st.lag_s ? `${usual}, up to ${seconds(st.max_lag_s)} at a pause` : usual;
}

// The newer of the REST answer and the stream's message, field by field (the stream wins where it
// has a value).
export function mergeStatus(rest, stream) {
  const a = flatStatus(rest) ?? {}, b = flatStatus(stream) ?? {};
  const out = { ...a };
  for (const [k, v] of Object.entries(b)) if (v !== null && v !== undefined) out[k] = v;
  return out;
}
