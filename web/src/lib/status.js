// The link and classifier status of issue 12 (REST /wearers/{id}/status and the stream's
// `status` message) in one flat shape for the page. Pure; tolerant of absent fields (null).

const num = (x) => (typeof x === 'number' && Number.isFinite(x) ? x : null);

export function flatStatus(s) {
  if (!s || typeof s !== 'object') return null;
  const link = typeof s.link === 'object' && s.link ? s.link : {};
  const counters = s.counters ?? link.counters ?? {};
  const cls = typeof s.state === 'object' && s.state ? s.state : {};
  const linkState = typeof s.link === 'string' ? s.link : (link.state ?? s.link_state ?? null);
  return {
    link_state: linkState,
    link_up: linkState === 'up' || link.up === true || s.link_up === true,
    source: link.source ?? s.source ?? null,
    frames: num(counters.frames ?? s.frames),
    crc_errors: num(counters.crc_errors ?? s.crc_errors),
    lost_samples: num(counters.lost_samples ?? s.lost_samples),
    link_downs: num(counters.link_downs ?? s.link_downs),
    gaps: num(counters.gaps ?? s.gaps),
    last_sample_t_s: num(s.last_sample_t_s ?? link.last_sample_t_s),
    state: typeof s.state === 'string' ? s.state : (cls.state ?? cls.name ?? null),
    probability: num(s.probability ?? cls.probability),
    method: s.method ?? s.classifier ?? cls.method ?? null,
    lag_s: num(s.lag_s ?? s.live_lag_s ?? cls.lag_s),
    episode: s.episode ?? s.episode_in_progress ?? null,
    uptime_s: num(s.uptime_s),
    version: s.version ?? null,
  };
}

// The newer of the REST answer and the stream's message, field by field (the stream wins where it
// has a value).
export function mergeStatus(rest, stream) {
  const a = flatStatus(rest) ?? {}, b = flatStatus(stream) ?? {};
  const out = { ...a };
  for (const [k, v] of Object.entries(b)) if (v !== null && v !== undefined) out[k] = v;
  return out;
}
