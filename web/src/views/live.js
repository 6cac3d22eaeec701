// One wearer, live: the insoles to scale with forces and COPs, a 10 s GRF strip chart per foot,
// the state badge (method, probability, lag), the link's health. Follows the stream at 25 Hz by
// drawing at most once per animation frame, and reconnects by itself.
import { useEffect, useRef, useState } from 'preact/hooks';
import uPlot from 'uplot';
import { html } from '../ui/html.js';
import { get } from '../api.js';
import { usePoll, useNow } from '../ui/hooks.js';
import { ErrorNote, ZoneNote } from '../ui/common.js';
import { live_model, STRIP_S } from '../lib/live_model.js';
import { live_stream } from '../ui/stream.js';
import { insole_painter, FULL_SCALE_N } from '../ui/insoles.js';
import { lagText, mergeStatus } from '../lib/status.js';
import { SENSOR_NAMES } from '../lib/geometry.js';
import * as fmt from '../lib/format.js';
import { localTime } from '../lib/time.js';

export const DEFAULT_HEIGHT_M = 1.7;

// Frame statistics the browser tests read (window.__insoledLive): durations of the last 2048
// frames that drew something, in ms (Performance API clock).
function frameStats() {
  const s = { frames: 0, samples_seen: 0, durations_ms: new Float64Array(2048), reconnects: 0 };
  window.__insoledLive = s;
  return s;
}

function stripChart(el, title, colour) {
  const opts = {
    title, width: el.clientWidth || 480, height: 150,
    scales: { x: { time: false }, y: { range: (u, min, max) => [0, Math.max(50, max * 1.1)] } },
    axes: [{ label: 'time (s, 0 = newest sample)', incrs: [1, 2, 5], values: (u, v) => v.map((x) => `${Math.round(x)} s`) },
      { label: 'GRF (N)', values: (u, v) => v.map((x) => `${x} N`), size: 56 }],
    series: [{ label: 't (s)' }, { label: 'GRF (N)', stroke: colour, width: 2, value: (u, v) => (v == null ? '–' : `${v.toFixed(1)} N`) }],
    legend: { show: false },
  };
  return new uPlot(opts, [[], []], el);
}

export function LiveView({ wearer }) {
  const id = wearer?.id;
  const tz = wearer?.tz ?? 'UTC';
  const height_m = wearer?.height_m ?? DEFAULT_HEIGHT_M;
  const now = useNow(1000);
  const canvasRef = useRef(null), leftRef = useRef(null), rightRef = useRef(null);
  const badgeRef = useRef(null), forcesRef = useRef(null);
  const [conn, setConn] = useState({ state: 'connecting' });
  const [streamStatus, setStreamStatus] = useState(null);
  const [lastSample, setLastSample] = useState(null);
  const rest = usePoll(() => get(`/wearers/${encodeURIComponent(id)}/status`), [id], 5000);

  useEffect(() => {
    if (!id) return undefined;
    const model = new live_model(25);
    const stats = frameStats();
    const painter = new insole_painter(canvasRef.current, height_m);
    const charts = [stripChart(leftRef.current, 'Left foot GRF (N), last 10 s', '#1d4ed8'),
      stripChart(rightRef.current, 'Right foot GRF (N), last 10 s', '#b91c1c')];
    const stream = new live_stream(id, model, (state, info) => {
      if (state === 'open' && info.connects > 1) stats.reconnects = info.connects - 1;
      setConn({ state, ...info });
    });
    window.__insoledStream = stream;  // for the browser tests (they drop the socket)
    let drawn = -1, raf = 0, lastSlow = 0, lastStatus = null;
    const frame = () => {
      raf = requestAnimationFrame(frame);
      if (model.version === drawn) return;
      const t0 = performance.now();
      drawn = model.version;
      const s = model.latest;
      painter.draw(s, model.traces());
      const [t, l, r] = model.strip();
      const newest = t.length ? t[t.length - 1] : 0;
      const rel = t.map((x) => x - newest);
      charts[0].setData([rel, l], false); charts[0].setScale('x', { min: -STRIP_S, max: 0 });
      charts[1].setData([rel, r], false); charts[1].setScale('x', { min: -STRIP_S, max: 0 });
      if (s && badgeRef.current) {
        const b = badgeRef.current;
        if (b.dataset.state !== s.state) {
          b.dataset.state = s.state ?? 'unknown';
          b.className = `badge state-${s.state ?? 'unknown'}`;
          b.querySelector('.badge-state').textContent = fmt.stateLabel(s.state);
        }
        b.querySelector('.badge-prob').textContent = fmt.percent(s.probability);
      }
      const dt = performance.now() - t0;
      stats.durations_ms[stats.frames % stats.durations_ms.length] = dt;
      stats.frames++;
      stats.samples_seen = model.samples.size;
      if (t0 - lastSlow > 250) {  // the force table and React state at 4 Hz, not per frame
        lastSlow = t0;
        if (s && forcesRef.current) {
          const cells = forcesRef.current.querySelectorAll('td');
          for (let i = 0; i < 10; i++) cells[i].textContent = fmt.newtons(s.forces_n[i]);
        }
        if (model.status !== lastStatus) { lastStatus = model.status; setStreamStatus(model.status); }
        if (s) setLastSample(s.t_s);
      }
    };
    raf = requestAnimationFrame(frame);
    const onResize = () => { painter.resize(); drawn = -1; for (const [c, el] of [[charts[0], leftRef.current], [charts[1], rightRef.current]]) c.setSize({ width: el.clientWidth, height: 150 }); };
    addEventListener('resize', onResize);
    return () => { cancelAnimationFrame(raf); stream.stop(); charts.forEach((c) => c.destroy()); removeEventListener('resize', onResize); };
  }, [id, height_m]);

  if (!id) return html`<h1 tabindex="-1">Live</h1><p>Choose a wearer on the <a href="#/wearers">wearers</a> page.</p>`;
  const st = mergeStatus(rest.data, streamStatus);
  const lastT = lastSample ?? st.last_sample_t_s;
  const connText = { connecting: 'Connecting…', open: 'Streaming', waiting: `Connection lost: retrying in ${((conn.retry_ms ?? 0) / 1000).toFixed(1)} s`, closed: 'Closed' }[conn.state];
  return html`<h1 tabindex="-1">Live: ${wearer.name ?? id}</h1>
    <${ZoneNote} tz=${tz} now=${now} />
    <${ErrorNote} error=${rest.error} />
    <div class="live-grid">
      <section aria-labelledby="badge-h" class="panel">
        <h2 id="badge-h">State</h2>
        <div ref=${badgeRef} id="state-badge" class="badge state-unknown" data-state="unknown" role="status" aria-live="polite">
          <span class="badge-state">Waiting for samples</span>
          <span class="badge-detail">probability <span class="badge-prob">–</span></span>
        </div>
        <dl class="figures">
          <div class="figure"><dt>Method</dt><dd id="live-method">${fmt.methodLabel(st.method)}</dd></div>
          <div class="figure"><dt>Lags the insole by</dt><dd id="live-lag">${lagText(st, fmt.seconds)}</dd></div>
        </dl>
        <h2>Link</h2>
        <dl class="figures" id="link-health">
          <div class="figure"><dt>Insole link</dt><dd id="link-state" data-state=${st.link_state ?? 'unknown'}><span class=${`chip link-${st.link_up ? 'up' : 'down'}`}>${st.link_up ? 'Connected' : st.link_state === 'connecting' ? 'Connecting' : st.link_state ? 'Down' : 'Unknown'}</span>${st.source ? ` (${st.source})` : ''}${st.last_error && !st.link_up ? html`<div class="small">${st.last_error}</div>` : ''}</dd></div>
          <div class="figure"><dt>Browser stream</dt><dd id="stream-state" data-state=${conn.state}>${connText}</dd></div>
          <div class="figure"><dt>Last sample</dt><dd>${lastT ? `${localTime(lastT, tz, { seconds: true })} (${fmt.ago(lastT, now)})` : 'none yet'}</dd></div>
          <div class="figure"><dt>Samples lost</dt><dd>${fmt.count(st.lost_samples, 'samples')}</dd></div>
          <div class="figure"><dt>CRC errors</dt><dd>${fmt.count(st.crc_errors, 'frames')}</dd></div>
          <div class="figure"><dt>Link downs</dt><dd>${fmt.count(st.link_downs, 'times')}</dd></div>
        </dl>
      </section>
      <section aria-labelledby="insoles-h" class="panel">
        <h2 id="insoles-h">Insoles (to scale, seen from above)</h2>
        <canvas ref=${canvasRef} id="insoles" class="insoles" role="img"
          aria-label="The two insoles seen from above: ten sensors coloured and sized by force, centre of pressure of each foot (orange) and combined (violet) with their last 2 s"></canvas>
        <p class="legend small">Dots: force, 0 to ${FULL_SCALE_N} N (dark blue to yellow). Orange: each foot's COP; violet: combined COP; lines: last 2 s.</p>
      </section>
      <section aria-labelledby="grf-h" class="panel wide">
        <h2 id="grf-h">Ground reaction force, last 10 s</h2>
        <div ref=${leftRef} class="strip" id="grf-left"></div>
        <div ref=${rightRef} class="strip" id="grf-right"></div>
        <table class="forces small" ref=${forcesRef}><caption>Sensor forces now (N)</caption>
          <thead><tr>${SENSOR_NAMES.map((n) => html`<th scope="col">${n}</th>`)}</tr></thead>
          <tbody><tr>${SENSOR_NAMES.map(() => html`<td>–</td>`)}</tr></tbody></table>
      </section>
    </div>`;
}
