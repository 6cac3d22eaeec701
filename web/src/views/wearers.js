// Every wearer this server holds (one at home, thousands at the hub), from the rows of
// GET /api/v1/wearers alone (one request per page: state, last seen, link, today's walking, the
// last 7 days and the wearer's own baseline in each row). Sorted and paged by the server (limit,
// cursor, sort); flagged rows (link down, no news from the home, walking fell) stand out.
//
// The filter: the API has no filter parameter (its query interface is the hub's too, and stays
// as it is), so with a filter set the view reads every page (1,000 rows each, in the server's
// order, at most MAX_SCAN_PAGES) and filters them here, then pages the matches itself; without
// one it asks the server for one page of PAGE_ROWS. Both reload every RELOAD_MS / SCAN_RELOAD_MS.
import { useEffect, useState } from 'preact/hooks';
import { html } from '../ui/html.js';
import { get, getAll } from '../api.js';
import { usePoll, useNow } from '../ui/hooks.js';
import { ErrorNote, Loading, StateChip } from '../ui/common.js';
import { ago, minutes, MISSING } from '../lib/format.js';
import { localTime, offsetLabel } from '../lib/time.js';
import { flags, matches, sortParam, changePercent, weekBars, SERVER_SORT } from '../lib/wearers.js';
import { rememberWearers, takePrefetched } from '../lib/known_wearers.js';

export const PAGE_ROWS = 100;
const SCAN_ROWS = 1000;
const MAX_SCAN_PAGES = 20;
const RELOAD_MS = 10000;
const SCAN_RELOAD_MS = 30000;

// [key, label, sortable by the server]
const COLUMNS = [
  ['name', 'Name', true], ['state', 'State', false], ['last_sample', 'Last seen', true], ['link', 'Link', false],
  ['walking_today', 'Walking today', true], ['week', 'Last 7 days against baseline', true],
  ['invalid_days', 'Days not valid (of 7)', true], ['flags', 'Needs a look', false],
];

// The query of the view's first page (main.js asks for it early).
export const firstPageQuery = () => ({ limit: PAGE_ROWS, sort: sortParam(DEFAULT_SORT.key, DEFAULT_SORT.dir) });
export const DEFAULT_SORT = { key: 'week', dir: 'asc' };  // the largest falls first

async function loadPage(sort, cursor) {
  const query = { limit: PAGE_ROWS, sort, cursor: cursor ?? undefined };
  const a = (cursor ? null : await takePrefetched({ limit: PAGE_ROWS, sort })) ?? await get('/wearers', query);
  rememberWearers(a.wearers, a.total);
  return { rows: a.wearers ?? [], total: a.total ?? (a.wearers ?? []).length, next: a.next_cursor ?? null, scanned: null };
}

async function loadAll(sort) {
  const rows = await getAll('/wearers', { limit: SCAN_ROWS, sort }, 'wearers', MAX_SCAN_PAGES);
  rememberWearers(rows, rows.length);
  return { rows, total: rows.length, next: null, scanned: rows.length };
}

function WeekBars({ w }) {
  const bars = weekBars(w);
  if (!bars.length) return null;
  const label = bars.map((b) => `${b.date}: ${b.walking_s === null ? 'no data' : minutes(b.walking_s)}${b.valid ? '' : ' (not valid)'}`).join('; ');
  return html`<svg class="week-bars" viewBox="0 0 70 20" width="70" height="20" role="img" aria-label=${`Walking per day, ${label}`}>
    ${bars.map((b, i) => html`<rect x=${i * 10 + 1} y=${20 - Math.max(1, b.h * 20)} width="8" height=${Math.max(1, b.h * 20)}
      class=${b.valid ? 'bar-valid' : 'bar-invalid'} />`)}</svg>`;
}

function Row({ w, now, link }) {
  const f = flags(w);
  const tz = w.tz ?? 'UTC';
  const change = changePercent(w.week_vs_baseline);
  const linkText = w.link === 'up' ? 'Connected' : w.link === 'connecting' ? 'Connecting' : w.link === 'unknown' || !w.link ? 'Never heard of' : 'Down';
  return html`<tr class=${f.length ? 'flagged' : ''} data-wearer=${w.id} data-flags=${f.join(',')}>
    <th scope="row"><a href=${link(w.id, 'live')}>${w.name ?? w.id}</a><div class="muted small">${w.id}${w.group ? ` · ${w.group}` : ''}</div></th>
    <td><${StateChip} state=${w.state} /></td>
    <td>${w.last_sample_t_s ? html`${localTime(w.last_sample_t_s, tz, { seconds: true })} <span class="muted">${tz} UTC${offsetLabel(w.last_sample_t_s, tz)}</span><div class="small">${ago(w.last_sample_t_s, now)}</div>` : 'never'}</td>
    <td><span class=${`chip link-${w.link === 'up' ? 'up' : 'down'}`}>${linkText}</span>${w.status_age_s >= 60 ? html`<div class="small">home's last status ${ago(now - w.status_age_s, now)}</div>` : ''}</td>
    <td>${minutes(w.walking_today_s)}</td>
    <td class="week"><${WeekBars} w=${w} /> <span>${w.week_walking_s === null || w.week_walking_s === undefined ? MISSING : `${minutes(w.week_walking_s)}/day`}</span>
      <span class="muted small"> baseline ${w.baseline_walking_s === null || w.baseline_walking_s === undefined ? MISSING : `${minutes(w.baseline_walking_s)}/day`}${change === null ? '' : `, ${change > 0 ? '+' : ''}${change} %`}</span></td>
    <td>${w.invalid_days_7d ?? MISSING}</td>
    <td>${f.length ? f.map((x) => html`<span class="chip warn">${x}</span> `) : html`<span class="muted">no</span>`}</td>
  </tr>`;
}

export function WearersView({ link }) {
  const now = useNow(1000);
  const [sort, setSort] = useState(DEFAULT_SORT);
  const [cursors, setCursors] = useState([null]);  // the cursors of the pages so far; the last is shown
  const [text, setText] = useState('');
  const [onlyFlagged, setOnlyFlagged] = useState(false);
  const [offset, setOffset] = useState(0);  // filtered mode: the first match shown
  const filtering = text.trim() !== '' || onlyFlagged;
  const sp = sortParam(sort.key, sort.dir);
  const cursor = cursors.at(-1);
  const { data, error, loading } = usePoll(() => (filtering ? loadAll(sp) : loadPage(sp, cursor)),
    [sp, filtering ? 'all' : cursor], filtering ? SCAN_RELOAD_MS : RELOAD_MS);
  const toggle = (key) => {
    setSort((s) => ({ key, dir: s.key === key && s.dir === 'asc' ? 'desc' : 'asc' }));
    setCursors([null]);
    setOffset(0);
  };
  const onFilter = (fn) => { fn(); setOffset(0); };

  let rows = [], first = 0, total = 0, hasPrev = false, hasNext = false, prev = null, next = null;
  if (data) {
    if (filtering) {
      const m = data.rows.filter((w) => matches(w, text, onlyFlagged));
      total = m.length;
      first = Math.min(offset, Math.max(0, total - 1));
      rows = m.slice(first, first + PAGE_ROWS);
      hasPrev = first > 0;
      hasNext = first + PAGE_ROWS < total;
      prev = () => setOffset(Math.max(0, first - PAGE_ROWS));
      next = () => setOffset(first + PAGE_ROWS);
    } else {
      rows = data.rows;
      total = data.total;
      first = (cursors.length - 1) * PAGE_ROWS;
      hasPrev = cursors.length > 1;
      hasNext = !!data.next;
      prev = () => setCursors((c) => c.slice(0, -1));
      next = () => setCursors((c) => [...c, data.next]);
    }
  }
  const flaggedHere = rows.filter((w) => flags(w).length).length;
  // "insoled:first-view" (Performance API, once per page load): the first frame painted with the
  // table filled, what the browser tests read as the first view's time (BENCHMARKS.md).
  useEffect(() => {
    if (!rows.length || performance.getEntriesByName('insoled:first-view').length) return;
    requestAnimationFrame(() => setTimeout(() => {
      if (!performance.getEntriesByName('insoled:first-view').length) performance.mark('insoled:first-view');
    }, 0));
  }, [rows.length > 0]);
  const sortLabel = COLUMNS.find(([k]) => k === sort.key)?.[1] ?? sort.key;
  const pager = (where) => data && (hasPrev || hasNext) && html`<nav class="pager" aria-label=${`Pages of wearers (${where})`}>
    <button type="button" id=${`page-prev-${where}`} disabled=${!hasPrev} onClick=${prev}>← Previous ${PAGE_ROWS}</button>
    <span id=${`page-range-${where}`}>${rows.length ? `${first + 1}–${first + rows.length}` : '0'} of ${total}</span>
    <button type="button" id=${`page-next-${where}`} disabled=${!hasNext} onClick=${next}>Next ${PAGE_ROWS} →</button></nav>`;

  return html`<h1 tabindex="-1">Wearers</h1>
    <div class="toolbar">
      <label for="filter">Filter</label>
      <input id="filter" type="search" placeholder="name, id or group" value=${text} onInput=${(e) => { const v = e.currentTarget.value; onFilter(() => setText(v)); }} />
      <label class="check"><input type="checkbox" id="only-flagged" checked=${onlyFlagged}
        onChange=${(e) => { const v = e.currentTarget.checked; onFilter(() => setOnlyFlagged(v)); }} /> Only those that need a look</label>
    </div>
    <${ErrorNote} error=${error} />
    ${loading && html`<${Loading} what="wearers" />`}
    ${pager('top')}
    ${data && html`<table class="wearers" id="wearers-table" data-total=${total} data-first=${first}>
      <caption>${filtering ? `${total} of ${data.scanned} wearers match` : `${total} ${total === 1 ? 'wearer' : 'wearers'}`}; ${rows.length ? `${first + 1}–${first + rows.length}` : 'none'} shown, sorted by ${sortLabel.toLowerCase()} (${sort.dir === 'asc' ? 'ascending' : 'descending'}); ${flaggedHere} of them need a look. Times in each wearer's own zone.</caption>
      <thead><tr>${COLUMNS.map(([k, label, sortable]) => html`<th scope="col" aria-sort=${sort.key === k ? (sort.dir === 'asc' ? 'ascending' : 'descending') : undefined}>
        ${sortable && SERVER_SORT[k] ? html`<button type="button" class="sort" data-sort=${k} onClick=${() => toggle(k)}>${label}${sort.key === k ? (sort.dir === 'asc' ? ' ▲' : ' ▼') : ''}</button>` : label}</th>`)}</tr></thead>
      <tbody>${rows.map((w) => html`<${Row} key=${w.id} w=${w} now=${now} link=${link} />`)}</tbody>
    </table>`}
    ${rows.length > 20 ? pager('bottom') : null}`;
}
