// Today (or another day): the episodes as a timeline coloured by state, link gaps drawn as gaps,
// details on hover and on keyboard focus, the day's totals; the episode in progress grows live.
import { useState } from 'preact/hooks';
import { html } from '../ui/html.js';
import { get, getAll } from '../api.js';
import { usePoll, useNow } from '../ui/hooks.js';
import { ErrorNote, Loading, ZoneNote } from '../ui/common.js';
import { daySegments, dayTotals, dayFraction, clipSegments, STATES } from '../lib/timeline.js';
import { dayBounds, localDate, localTime, addDays } from '../lib/time.js';
import * as fmt from '../lib/format.js';

// Everything of `date` the API holds: {episodes, gaps}.
export async function loadDay(id, date) {
  const p = `/wearers/${encodeURIComponent(id)}`;
  const [episodes, gapsAnswer] = await Promise.all([
    getAll(`${p}/episodes`, { from: date, to: date, limit: 1000 }, 'episodes'),
    get(`${p}/gaps`, { from: date, to: date }),
  ]);
  return { episodes, gaps: Array.isArray(gapsAnswer) ? gapsAnswer : gapsAnswer.gaps ?? [] };
}

function describe(seg, tz) {
  const span = `${localTime(seg.start, tz, { seconds: true })}–${localTime(seg.end, tz, { seconds: true })}`;
  const d = fmt.duration(seg.end - seg.start);
  if (seg.kind === 'gap') return `No data (link gap) ${span}, ${d}`;
  const e = seg.episode;
  const bits = [`${fmt.stateLabel(seg.kind)} ${span}, ${d}`];
  if (seg.kind === 'walking') bits.push(`${fmt.steps(e.steps)}, ${fmt.cadence(e.cadence_spm)}`);
  bits.push(`by ${fmt.methodLabel(e.classifier)}, confidence ${fmt.percent(e.mean_confidence)}`);
  if (e.in_progress) bits.push('in progress');
  else if (e.cut_short) bits.push('cut short by a gap or stop');
  return bits.join('; ');
}

const W = 1000, H = 64;

// One tab stop for the whole timeline (roving tabindex): arrow keys, Home and End move between
// the marks, each shows its details as it gets focus.
function onTimelineKey(ev) {
  const marks = [...ev.currentTarget.querySelectorAll('rect.seg')];
  const i = marks.indexOf(document.activeElement);
  const next = { ArrowRight: i + 1, ArrowDown: i + 1, ArrowLeft: i - 1, ArrowUp: i - 1, Home: 0, End: marks.length - 1 }[ev.key];
  if (next === undefined || i < 0 || !marks.length) return;
  ev.preventDefault();
  marks[Math.max(0, Math.min(marks.length - 1, next))].focus();
}

// What the timeline shows: the whole day, or the last hour or ten minutes before now (short
// episodes are a pixel wide on a whole day). tick_s: the axis labels' spacing.
export const WINDOWS = { day: { label: 'whole day', tick_s: 3 * 3600 }, hour: { label: 'last hour', span_s: 3600, tick_s: 600 },
  ten: { label: 'last 10 min', span_s: 600, tick_s: 120 } };

function Timeline({ segments, start, end, dayStart, dayEnd, tick_s, tz, picked, onPick }) {
  const ticks = [];
  for (let t = dayStart + Math.ceil((start - dayStart) / tick_s) * tick_s; t <= end; t += tick_s) ticks.push(t);
  const current = picked !== null && picked < segments.length ? picked : segments.length - 1;
  const x = (t) => dayFraction(t, start, end) * W;
  return html`<svg class="timeline" id="timeline" viewBox=${`0 0 ${W} ${H + 22}`} preserveAspectRatio="none" role="group"
      aria-label="Timeline of the day: one mark per episode or gap; arrow keys step through them" onKeyDown=${onTimelineKey}>
    <defs><pattern id="gap-hatch" width="6" height="6" patternUnits="userSpaceOnUse" patternTransform="rotate(45)">
      <rect width="6" height="6" fill="#fff" /><line x1="0" y1="0" x2="0" y2="6" stroke="#b91c1c" stroke-width="3" /></pattern></defs>
    <rect x="0" y="0" width=${W} height=${H} class="tl-bg" />
    ${segments.map((s, i) => html`<rect class=${`seg seg-${s.kind}`} tabindex=${i === current ? '0' : '-1'} role="img"
        x=${x(s.start)} y="0" width=${Math.max(0.5, x(s.end) - x(s.start))} height=${H}
        data-kind=${s.kind} data-start=${s.start} data-end=${s.end}
        data-episode-start=${s.episode ? s.episode.start_t_s : ''} data-in-progress=${s.episode?.in_progress ? 'true' : ''}
        aria-label=${describe(s, tz)} onMouseEnter=${() => onPick(i)} onFocus=${() => onPick(i)}><title>${describe(s, tz)}</title></rect>`)}
    ${ticks.map((t) => html`<g>
      <line x1=${x(t)} x2=${x(t)} y1=${H} y2=${H + 6} class="tick" />
      <text x=${Math.min(W - 40, Math.max(0, x(t) - 18))} y=${H + 19} class="tick-label">${t >= dayEnd ? '24:00' : localTime(t, tz)}</text></g>`)}
  </svg>`;
}

export function TodayView({ wearer }) {
  const id = wearer?.id;
  const tz = wearer?.tz ?? 'UTC';
  const now = useNow(1000);
  const today = localDate(now, tz);
  const [date, setDate] = useState(null);
  const day = date ?? today;
  const isToday = day === today;
  const { data, error, loading } = usePoll(() => loadDay(id, day), [id, day], isToday ? 5000 : null);
  const [picked, setPicked] = useState(null);
  const [win, setWin] = useState('day');
  if (!id) return html`<h1 tabindex="-1">Today</h1><p>Choose a wearer on the <a href="#/wearers">wearers</a> page.</p>`;
  const [start, end] = dayBounds(day, tz);
  const segments = data ? daySegments(data.episodes, data.gaps, start, end, isToday ? now : end) : [];
  const totals = dayTotals(segments, start, end);
  const w = WINDOWS[win];
  const viewEnd = w.span_s ? Math.min(end, isToday ? now : end) : end;
  const viewStart = w.span_s ? Math.max(start, viewEnd - w.span_s) : start;
  const shown = clipSegments(segments, viewStart, viewEnd);
  const pickedSeg = picked !== null ? shown[picked] : null;
  return html`<h1 tabindex="-1">${isToday ? 'Today' : day}: ${wearer.name ?? id}</h1>
    <${ZoneNote} tz=${tz} now=${start + 1} />
    <div class="toolbar">
      <button type="button" onClick=${() => setDate(addDays(day, -1))}>← Previous day</button>
      <label for="day">Day</label>
      <input id="day" type="date" value=${day} max=${today} onChange=${(e) => e.currentTarget.value && setDate(e.currentTarget.value)} />
      <button type="button" disabled=${isToday} onClick=${() => setDate(addDays(day, 1) >= today ? null : addDays(day, 1))}>Next day →</button>
    </div>
    <${ErrorNote} error=${error} />
    ${loading && html`<${Loading} what="the day's episodes" />`}
    <dl class="figures totals" id="day-totals">
      <div class="figure"><dt>Walking</dt><dd id="total-walking">${fmt.duration(totals.walking_s)}</dd></div>
      <div class="figure"><dt>Standing</dt><dd id="total-standing">${fmt.duration(totals.standing_s)}</dd></div>
      <div class="figure"><dt>Off feet</dt><dd id="total-off-feet">${fmt.duration(totals.off_feet_s)}</dd></div>
      <div class="figure"><dt>No data (gaps)</dt><dd id="total-gaps">${fmt.duration(totals.gap_s)}</dd></div>
      <div class="figure"><dt>Walking bouts</dt><dd id="total-bouts">${fmt.count(totals.walking_bouts, 'bouts')}</dd></div>
      <div class="figure"><dt>Steps</dt><dd id="total-steps">${fmt.steps(totals.steps)}</dd></div>
    </dl>
    <section class="panel wide" aria-labelledby="tl-h">
      <h2 id="tl-h">Timeline ${localTime(viewStart, tz)}–${viewEnd >= end ? '24:00' : localTime(viewEnd, tz)}</h2>
      <fieldset class="toolbar"><legend>Show</legend>
        ${Object.entries(WINDOWS).map(([k, v]) => html`<label class="check"><input type="radio" name="window" value=${k} checked=${win === k}
          onChange=${() => { setWin(k); setPicked(null); }} /> ${v.label}</label>`)}</fieldset>
      <ul class="key small">${[...STATES, 'gap'].map((s) => html`<li><span class=${`swatch seg-${s}`}></span>${fmt.stateLabel(s)}</li>`)}<li><span class="swatch blank"></span>Nothing recorded</li></ul>
      <${Timeline} segments=${shown} start=${viewStart} end=${viewEnd} dayStart=${start} dayEnd=${end} tick_s=${w.tick_s} tz=${tz} picked=${picked} onPick=${setPicked} />
      <p id="segment-detail" class="detail" aria-live="polite">${pickedSeg ? describe(pickedSeg, tz) : 'Point at a mark, or Tab to the timeline and use the arrow keys, for its details.'}</p>
    </section>`;
}
