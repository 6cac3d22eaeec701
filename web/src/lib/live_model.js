// The live view's state, fed by the WebSocket messages of issue 12 (`sample`, `episode`,
// `status`). Pure apart from holding state: no DOM, no socket; the view reads it once per frame.

import { ring } from './ring.js';

const pair = (v) => {
  if (Array.isArray(v) && v.length >= 2) return { x_m: Number(v[0]), y_m: Number(v[1]) };
  if (v && typeof v === 'object' && 'x_m' in v) return { x_m: Number(v.x_m), y_m: Number(v.y_m) };
  if (v && typeof v === 'object' && 'x' in v) return { x_m: Number(v.x), y_m: Number(v.y) };
  return null;
};

// One sample message in the page's own shape: {t_s, forces_n[10], cop_l, cop_r, cop (each
// {x_m, y_m} or null when that foot carries no load), grf_l_n, grf_r_n, state, probability}.
// Returns null for a message that is not a usable sample.
export function normalizeSample(m) {
  const forces = m.forces_n ?? m.force_n ?? m.forces;
  if (!Array.isArray(forces) || forces.length !== 10 || typeof m.t_s !== 'number') return null;
  const f = forces.map(Number);
  const sumL = f.slice(0, 5).reduce((a, b) => a + b, 0), sumR = f.slice(5).reduce((a, b) => a + b, 0);
  const cop = m.cop_m ?? m.cop ?? {};
  return {
    t_s: m.t_s,
    forces_n: f,
    cop_l: pair(m.cop_l_m ?? cop.l ?? cop.left),
    cop_r: pair(m.cop_r_m ?? cop.r ?? cop.right),
    cop: pair(m.cop_c_m ?? m.cop_combined_m ?? cop.combined ?? cop.c ?? (Array.isArray(cop) ? cop : null)),
    grf_l_n: Number(m.grf_l_n ?? m.grf_n?.[0] ?? m.grf?.l ?? sumL),
    grf_r_n: Number(m.grf_r_n ?? m.grf_n?.[1] ?? m.grf?.r ?? sumR),
    state: m.state ?? null,
    probability: typeof m.probability === 'number' ? m.probability : null,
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
    } else if (Array.isArray(m.messages ?? m.history)) {
      for (const x of m.messages ?? m.history) this.take(x);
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
