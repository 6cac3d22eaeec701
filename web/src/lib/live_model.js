// The live view's state, fed by the stream's WebSocket messages (docs/api.md) (`sample`, `episode`,
// `status`). Pure apart from holding state: no DOM, no socket; the view reads it once per frame.

import { ring } from './ring.js';

const finite = (x) => typeof x === 'number' && Number.isFinite(x);

// {x_m, y_m} from [x, y], {x, y} or {x_m, y_m}; null when absent or not finite (an unloaded foot:
// the server sends null for a COP it cannot compute).
const pair = (v) => {
  let x, y;
  if (Array.isArray(v)) [x, y] = v;
  else if (v && typeof v === 'object') { x = v.x_m ?? v.x; y = v.y_m ?? v.y; }
  return finite(x) && finite(y) ? { x_m: x, y_m: y } : null;
};

// One sample message (docs/api.md, "Live stream": {"type":"sample", "t_s", "force_n":[10],
// "grf_l_n", "grf_r_n", "cop_m":{"x","y"}, "cop_l_m", "cop_r_m", "state", "probability"}) in the
// page's own shape: {t_s, forces_n[10], cop_l, cop_r, cop (each {x_m, y_m} or null), grf_l_n,
// grf_r_n, state, probability}. null for a message that is not a usable sample.
export function normalizeSample(m) {
  const forces = m.force_n ?? m.forces_n;
  if (!Array.isArray(forces) || forces.length !== 10 || !finite(m.t_s)) return null;
  const f = forces.map((x) => (finite(x) ? x : 0));
  const sum = (a) => a.reduce((x, y) => x + y, 0);
  return {
    t_s: m.t_s,
    forces_n: f,
    cop_l: pair(m.cop_l_m),
    cop_r: pair(m.cop_r_m),
    cop: pair(m.cop_m),
    grf_l_n: finite(m.grf_l_n) ? m.grf_l_n : sum(f.slice(0, 5)),
    grf_r_n: finite(m.grf_r_n) ? m.grf_r_n : sum(f.slice(5)),
    state: m.state ?? null,
    probability: finite(m.probability) ? m.probability : null,
  };
}

export const STRIP_S = 10;   // the GRF strip chart's width
export const TRACE_S = 2;    // the COP traces' length

export class live_model {
  // rate_hz: the stream's sample rate (sizes the rings with room to spare).
  constructor(rate_hz = 25) {
    const cap = Math.ceil(rate_hz * STRIP_S * 2) + 16;
    this.samples = new ring(['t_s', 'grf_l_n', 'grf_r_n', 'lx', 'ly', 'rx', 'ry', 'cx', 'cy'], cap);
    this.latest = null;        // the newest normalized sample
    this.status = null;        // the newest status message, as sent
    this.episodes = [];        // the last episode events, newest last (at most 20)
    this.dropped = 0;          // messages that were not understood
    this.version = 0;          // +1 at every change, so a view redraws only when needed
  }

  // Takes one parsed message; returns its type, or null when it was dropped.
  take(m) {
    if (!m || typeof m !== 'object') { this.dropped++; return null; }
    if (m.type === 'sample') {
      const s = normalizeSample(m);
      if (!s) { this.dropped++; return null; }
      // The history replayed after a reconnect can overlap what we hold: keep time increasing.
      const last = this.samples.last('t_s');
      if (last !== undefined && s.t_s <= last) return 'sample';
      this.samples.push({
        t_s: s.t_s, grf_l_n: s.grf_l_n, grf_r_n: s.grf_r_n,
        lx: s.cop_l?.x_m, ly: s.cop_l?.y_m, rx: s.cop_r?.x_m, ry: s.cop_r?.y_m, cx: s.cop?.x_m, cy: s.cop?.y_m,
      });
      this.latest = s;
    } else if (m.type === 'status') {
      this.status = m;
    } else if (m.type === 'episode') {
      this.episodes.push(m);
      if (this.episodes.length > 20) this.episodes.shift();
    } else if (m.type === 'history') {
      // The first message of every connection: the last 10 s of samples and the recent episode
      // events, oldest first (docs/api.md). After a reconnect it overlaps what is held; the
      // sample branch keeps time increasing and the episodes are the server's recent list.
      if (!Array.isArray(m.samples) || !Array.isArray(m.episodes)) { this.dropped++; return null; }
      for (const x of m.samples) this.take(x);
      this.episodes = [];
      for (const x of m.episodes) this.take(x);
      this.version++;
      return 'history';
    } else {
      this.dropped++;
      return null;
    }
    this.version++;
    return m.type;
  }

  // The GRF strip chart's data over the last STRIP_S seconds before the newest sample, as uPlot
  // wants it: [t_s[], grf_l_n[], grf_r_n[]].
  strip() {
    const t = this.samples.last('t_s');
    if (t === undefined) return [[], [], []];
    const d = this.samples.since('t_s', t - STRIP_S, ['grf_l_n', 'grf_r_n']);
    return [d.t_s, d.grf_l_n, d.grf_r_n];
  }

  // COP traces of the last TRACE_S seconds: {l: [[x,y]...], r: [...], c: [...]} (NaN = unloaded).
  traces() {
    const t = this.samples.last('t_s');
    if (t === undefined) return { l: [], r: [], c: [] };
    const d = this.samples.since('t_s', t - TRACE_S, ['lx', 'ly', 'rx', 'ry', 'cx', 'cy']);
    const zip = (a, b) => a.map((x, i) => [x, b[i]]);
    return { l: zip(d.lx, d.ly), r: zip(d.rx, d.ry), c: zip(d.cx, d.cy) };
  }
}
