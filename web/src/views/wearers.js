// Every wearer this server holds: state, last seen, link, today's walking against the wearer's
// own last 7 days; sortable and filterable; flagged rows (link down, walking fell) stand out.
import { useState } from 'preact/hooks';
import { html } from '../ui/html.js';
import { get, listOf } from '../api.js';
import { usePoll, useNow } from '../ui/hooks.js';
import { ErrorNote, Loading, StateChip } from '../ui/common.js';
import { ago, minutes, MISSING } from '../lib/format.js';
import { localDate, localTime, addDays, offsetLabel, wallClock } from '../lib/time.js';
import { walkingAgainstWeek, flags, sortWearers, filterWearers } from '../lib/wearers.js';

// The wearers with `walking` (walkingAgainstWeek) added from their last 8 daily summaries.
async function loadWearers() {
  const list = listOf(await get('/wearers'), 'wearers');
  const now = Date.now() / 1000;
  return Promise.all(list.map(async (w) => {
    const tz = w.tz ?? 'UTC';
    const today = localDate(now, tz);
    try {
      const days = listOf(await get(`/wearers/${encodeURIComponent(w.id)}/summaries/daily`, { from: addDays(today, -7), to: today }), 'days');
      const t = days.find((d) => d.date === today) ?? null;
      const week = days.filter((d) => d.date !== today);
      return { ...w, walking: walkingAgainstWeek(t, week, wallClock(now, tz).hour) };
    } catch {
      return { ...w, walking: null };
    }
  }));
}

const COLUMNS = [
  ['name', 'Name'], ['state', 'State'], ['last_sample', 'Last seen'], ['link', 'Link'],
  ['walking', 'Walking today'], ['flags', 'Needs a look'],
];

export function WearersView({ link }) {
  const now = useNow(1000);
  const { data, error, loading } = usePoll(loadWearers, [], 10000);
  const [sort, setSort] = useState({ key: 'flags', dir: 'desc' });
  const [text, setText] = useState('');
  const [onlyFlagged, setOnlyFlagged] = useState(false);
  const rows = data ? sortWearers(filterWearers(data, text, onlyFlagged), sort.key, sort.dir) : [];
  const toggle = (key) => setSort((s) => ({ key, dir: s.key === key && s.dir === 'asc' ? 'desc' : 'asc' }));

  return html`<h1 tabindex="-1">Wearers</h1>
    <div class="toolbar">
      <label for="filter">Filter</label>
      <input id="filter" type="search" placeholder="name, id or group" value=${text} onInput=${(e) => setText(e.currentTarget.value)} />
      <label class="check"><input type="checkbox" id="only-flagged" checked=${onlyFlagged}
        onChange=${(e) => setOnlyFlagged(e.currentTarget.checked)} /> Only those that need a look</label>
    </div>
    <${ErrorNote} error=${error} />
    ${loading && html`<${Loading} what="wearers" />`}
    ${data && html`<table class="wearers" id="wearers-table">
      <caption>${rows.length} of ${data.length} wearers. Times in each wearer's own zone.</caption>
      <thead><tr>${COLUMNS.map(([k, label]) => html`<th scope="col" aria-sort=${sort.key === k ? (sort.dir === 'asc' ? 'ascending' : 'descending') : 'none'}>
        <button type="button" class="sort" onClick=${() => toggle(k)}>${label}${sort.key === k ? (sort.dir === 'asc' ? ' ▲' : ' ▼') : ''}</button></th>`)}</tr></thead>
      <tbody>${rows.map((w) => {
        const f = flags(w);
        const tz = w.tz ?? 'UTC';
        const c = w.walking;
        return html`<tr class=${f.length ? 'flagged' : ''} data-wearer=${w.id}>
          <th scope="row"><a href=${link(w.id, 'live')}>${w.name ?? w.id}</a><div class="muted small">${w.id}${w.group ? ` · ${w.group}` : ''}</div></th>
          <td><${StateChip} state=${w.state} /></td>
          <td>${w.last_sample_t_s ? html`${localTime(w.last_sample_t_s, tz, { seconds: true })} <span class="muted">${tz} UTC${offsetLabel(w.last_sample_t_s, tz)}</span><div class="small">${ago(w.last_sample_t_s, now)}</div>` : 'never'}</td>
          <td><span class=${`chip link-${w.link === 'up' ? 'up' : 'down'}`}>${w.link === 'up' ? 'Connected' : (w.link === 'connecting' ? 'Connecting' : 'Down')}</span></td>
          <td>${c ? html`${minutes(c.today_min * 60)} <span class="muted">usual by now: ${c.expected_min === null ? MISSING : minutes(c.expected_min * 60)}</span>` : MISSING}</td>
          <td>${f.length ? f.map((x) => html`<span class="chip warn">${x}</span> `) : html`<span class="muted">no</span>`}</td>
        </tr>`;
      })}</tbody>
    </table>`}`;
}
