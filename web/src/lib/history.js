// The history view's transforms of the API's daily summaries (field names of
// core/daily_summary.hpp). Pure.

import { dateRange } from './time.js';

// One row per date from `from` to `to` (oldest first): the API's summary, or for a date without
// one {date, missing: true, valid: false, coverage_s: 0}.
export function historyRows(days, from, to) {
  const byDate = new Map(days.map((d) => [d.date, d]));
  return dateRange(from, to).map((date) => byDate.get(date) ?? { date, missing: true, valid: false, coverage_s: 0 });
}

// Whether a row counts in averages: a valid, complete (not today's partial) day.
export const countsInAverages = (row) => row.valid === true && !row.partial && !row.missing;

// Means over the days that count only: walking minutes, steps, bouts a day; cadence as total steps
// over total walking minutes of those days (steps/min). {days, walking_min, steps, bouts, cadence_spm}
// with nulls when no day counts.
export function averages(rows) {
  const use = rows.filter(countsInAverages);
  const n = use.length;
  if (n === 0) return { days: 0, walking_min: null, steps: null, bouts: null, cadence_spm: null };
  const sum = (f) => use.reduce((a, r) => a + (Number(r[f]) || 0), 0);
  const walking_s = sum('walking_s');
  return {
    days: n,
    walking_min: walking_s / 60 / n,
    steps: sum('steps') / n,
    bouts: sum('walking_bouts') / n,
    cadence_spm: walking_s > 0 ? sum('steps') / (walking_s / 60) : null,
  };
}

export const BANDS = [
  { key: 'bouts_lt10s', label: '< 10 s' },
  { key: 'bouts_10_30s', label: '10–30 s' },
  { key: 'bouts_30_60s', label: '30–60 s' },
  { key: 'bouts_ge60s', label: '≥ 60 s' },
];

// Series for the charts: x in seconds (UTC midnight of each date: one day = 86400), walking minutes
// split into counting days and the others (drawn differently), steps and cadence (null when none).
export function chartSeries(rows) {
  const x = [], walkValid = [], walkOther = [], steps = [], cadence = [], coverage_h = [];
  for (const r of rows) {
    x.push(Date.parse(`${r.date}T00:00:00Z`) / 1000);
    const wm = r.missing ? null : (r.walking_s ?? 0) / 60;
    walkValid.push(countsInAverages(r) ? wm : null);
    walkOther.push(countsInAverages(r) ? null : wm);
    steps.push(r.missing ? null : r.steps ?? null);
    cadence.push(r.missing || !r.cadence_spm ? null : r.cadence_spm);
    coverage_h.push((r.coverage_s ?? 0) / 3600);
  }
  return { x, walkValid, walkOther, steps, cadence, coverage_h };
}

// Why a day is left out of averages, in words, or '' when it counts.
export function exclusionReason(row, min_coverage_h = 10) {
  if (row.missing) return 'no data';
  if (row.partial) return 'today, still in progress';
  if (!row.valid) return `worn less than ${min_coverage_h} h`;
  return '';
}
