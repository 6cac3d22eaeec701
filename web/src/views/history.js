// The last 7, 30 or 90 days: walking minutes per day, bouts by duration band, steps, cadence and
// coverage; days that are not valid are marked and kept out of the averages.
import { useEffect, useRef, useState } from 'preact/hooks';
import uPlot from 'uplot';
import { html } from '../ui/html.js';
import { get, listOf } from '../api.js';
import { usePoll, useNow } from '../ui/hooks.js';
import { ErrorNote, Loading, ZoneNote } from '../ui/common.js';
import { historyRows, averages, chartSeries, exclusionReason, BANDS, countsInAverages } from '../lib/history.js';
import { localDate, addDays } from '../lib/time.js';
import * as fmt from '../lib/format.js';

const RANGES = [7, 30, 90];
const DAY_S = 86400;
// x of the chart: the date's UTC midnight in seconds; written back as "12-16".
const dateLabel = (x_s) => new Date(Math.round(x_s) * 1000).toISOString().slice(5, 10);

// One uPlot chart of the rows: kind 'walking' (bars, valid days green, the others grey) or 'steps'
// (steps as bars, cadence as a line on its own axis).
function Chart({ rows, kind }) {
  const ref = useRef(null);
  useEffect(() => {
    const s = chartSeries(rows);
    const el = ref.current;
    const bars = uPlot.paths.bars({ size: [0.7, 40] });
    const x = { time: false, range: (_, a, b) => [a - 0.6 * DAY_S, b + 0.6 * DAY_S] };
    const xAxis = { label: 'local date', incrs: [DAY_S, 2 * DAY_S, 7 * DAY_S, 14 * DAY_S], values: (_, v) => v.map(dateLabel) };
    const opts = kind === 'walking' ? {
      title: 'Walking minutes per day (min)',
      scales: { x, y: { range: (_, a, b) => [0, Math.max(10, b * 1.1)] } },
      axes: [xAxis, { label: 'walking (min)', values: (_, v) => v.map((y) => `${y} min`), size: 64 }],
      series: [{},
        { label: 'valid day (min)', stroke: '#166534', fill: '#16a34a', paths: bars, points: { show: false } },
        { label: 'not valid / partial (min)', stroke: '#6b7280', fill: '#d1d5db', paths: bars, points: { show: false } }],
      data: [s.x, s.walkValid, s.walkOther],
    } : {
      title: 'Steps per day (steps) and cadence (steps/min)',
      scales: { x, y: { range: (_, a, b) => [0, Math.max(100, b * 1.1)] }, spm: { range: [0, 140] } },
      axes: [xAxis, { label: 'steps', values: (_, v) => v.map((y) => `${y}`), size: 64 },
        { scale: 'spm', side: 1, label: 'cadence (steps/min)', grid: { show: false }, size: 56 }],
      series: [{},
        { label: 'steps', stroke: '#1e3a8a', fill: '#93c5fd', paths: bars, points: { show: false } },
        { label: 'cadence (steps/min)', scale: 'spm', stroke: '#b45309', width: 2, points: { show: true, size: 6 } }],
      data: [s.x, s.steps, s.cadence],
    };
    const u = new uPlot({ width: el.clientWidth || 700, height: 220, legend: { show: false }, ...opts }, opts.data, el);
    const onResize = () => u.setSize({ width: el.clientWidth, height: 220 });
    addEventListener('resize', onResize);
    return () => { u.destroy(); removeEventListener('resize', onResize); };
  }, [rows, kind]);
  return html`<div ref=${ref} class="chart" id=${`history-${kind}`} role="img"
    aria-label=${kind === 'walking' ? 'Bar chart of walking minutes per day; the table below holds the same numbers' : 'Bar chart of steps per day with cadence as a line; the table below holds the same numbers'}></div>`;
}

export function HistoryView({ wearer }) {
  const id = wearer?.id;
  const tz = wearer?.tz ?? 'UTC';
  const now = useNow(60000);
  const [n, setN] = useState(7);
  const today = localDate(now, tz);
  const from = addDays(today, -(n - 1));
  const { data, error, loading } = usePoll(async () => listOf(await get(`/wearers/${encodeURIComponent(id)}/summaries/daily`, { from, to: today }), 'days'), [id, from, today], 60000);
  if (!id) return html`<h1 tabindex="-1">History</h1><p>Choose a wearer on the <a href="#/wearers">wearers</a> page.</p>`;
  const rows = data ? historyRows(data, from, today) : [];
  const avg = averages(rows);
  const maxBouts = Math.max(1, ...rows.map((r) => r.walking_bouts ?? 0));
  return html`<h1 tabindex="-1">History: ${wearer.name ?? id}</h1>
    <${ZoneNote} tz=${tz} now=${now} />
    <fieldset class="toolbar"><legend>Days</legend>
      ${RANGES.map((r) => html`<label class="check"><input type="radio" name="range" value=${r} checked=${n === r} onChange=${() => setN(r)} /> last ${r} days</label>`)}
    </fieldset>
    <${ErrorNote} error=${error} />
    ${loading && html`<${Loading} what="daily summaries" />`}
    ${data && html`
      <dl class="figures" id="history-averages">
        <div class="figure"><dt>Days that count</dt><dd>${avg.days} of ${rows.length} days</dd></div>
        <div class="figure"><dt>Walking a day</dt><dd>${fmt.fixed(avg.walking_min ?? NaN, 0, 'min')}</dd></div>
        <div class="figure"><dt>Steps a day</dt><dd>${fmt.steps(avg.steps ?? NaN)}</dd></div>
        <div class="figure"><dt>Bouts a day</dt><dd>${fmt.fixed(avg.bouts ?? NaN, 1, 'bouts')}</dd></div>
        <div class="figure"><dt>Cadence</dt><dd>${fmt.cadence(avg.cadence_spm ?? NaN)}</dd></div>
      </dl>
      <p class="small muted">Averages use valid, complete days only (at least 10 h of wear); the others are grey in the chart and marked in the table.</p>
      <${Chart} rows=${rows} kind="walking" />
      <${Chart} rows=${rows} kind="steps" />
      <div class="table-wrap"><table class="history" id="history-table">
        <caption>One row per day (${tz} local dates)</caption>
        <thead><tr><th scope="col">Date</th><th scope="col">Counts?</th><th scope="col">Coverage (h)</th><th scope="col">Walking (min)</th>
          <th scope="col">Bouts by duration</th><th scope="col">Steps</th><th scope="col">Cadence (steps/min)</th></tr></thead>
        <tbody>${[...rows].reverse().map((r) => html`<tr class=${countsInAverages(r) ? '' : 'excluded'} data-date=${r.date}>
          <th scope="row">${r.date}</th>
          <td>${countsInAverages(r) ? 'yes' : html`<span class="chip warn">no: ${exclusionReason(r)}</span>`}</td>
          <td><span class="cov"><span class="cov-bar" style=${{ width: `${Math.min(100, (r.coverage_s / 86400) * 100)}%` }}></span></span> ${fmt.hours(r.coverage_s)}</td>
          <td>${r.missing ? fmt.MISSING : fmt.minutes(r.walking_s)}</td>
          <td>${r.missing ? fmt.MISSING : html`<span class="bands" aria-label=${BANDS.map((b) => `${b.label}: ${r[b.key] ?? 0}`).join(', ')}>
            ${BANDS.map((b, i) => html`<span class=${`band band-${i}`} style=${{ width: `${((r[b.key] ?? 0) / maxBouts) * 8}em` }} title=${`${b.label}: ${r[b.key] ?? 0} bouts`}></span>`)}</span>
            <span class="small">${BANDS.map((b) => `${b.label}: ${r[b.key] ?? 0}`).join(' · ')} bouts</span>`}</td>
          <td>${r.missing ? fmt.MISSING : fmt.steps(r.steps)}</td>
          <td>${r.missing ? fmt.MISSING : fmt.cadence(r.cadence_spm)}</td>
        </tr>`)}</tbody>
      </table></div>`}`;
}
