// Export: the daily summaries of a date range as JSON, CSV or FHIR through the REST API, and,
// for admins, an API token for a script.
import { useState } from 'preact/hooks';
import { html } from '../ui/html.js';
import { request, explain } from '../api.js';
import { useNow } from '../ui/hooks.js';
import { ErrorNote, ZoneNote } from '../ui/common.js';
import { dispositionName, FORMATS, rangeProblem } from '../lib/download.js';
import { localDate, addDays } from '../lib/time.js';

function TokenForm({ session }) {
  const [token, setToken] = useState(null);
  const [error, setError] = useState('');
  const create = async (ev) => {
    ev.preventDefault();
    const f = new FormData(ev.currentTarget);
    setError('');
    try {
      const days = Number(f.get('days'));
      setToken(await request('POST', '/tokens', { body: { user: String(f.get('user')), ...(days > 0 ? { expires_days: days } : {}) } }));
    } catch (e) { setError(explain(e)); }
  };
  return html`<section class="panel" aria-labelledby="token-h">
    <h2 id="token-h">API token for a script</h2>
    <form onSubmit=${create} class="inline-form">
      <label for="token-user">For user</label><input id="token-user" name="user" value=${session.user} required />
      <label for="token-days">Expires after (days, 0 = never)</label><input id="token-days" name="days" type="number" min="0" max="3650" value="90" />
      <button type="submit" id="token-create">Create token</button>
    </form>
    <${ErrorNote} error=${error} />
    ${token && html`<p>Copy it now: it is shown only once.</p><pre class="token" id="new-token" tabindex="0">${token.token}</pre>
      <p class="small">Use it as <code>Authorization: Bearer …</code>${token.id !== undefined ? ` (token id ${token.id})` : ''}.</p>`}
  </section>`;
}

export function ExportView({ wearers, session }) {
  const now = useNow(60000);
  const [wearerId, setWearerId] = useState(null);
  const w = wearers.find((x) => x.id === wearerId) ?? wearers[0];
  const tz = w?.tz ?? 'UTC';
  const today = localDate(now, tz);
  const [from, setFrom] = useState(addDays(today, -29));
  const [to, setTo] = useState(today);
  const [format, setFormat] = useState('csv');
  const [result, setResult] = useState(null);
  const [error, setError] = useState('');
  const problem = rangeProblem(from, to, today);

  const run = async (ev) => {
    ev.preventDefault();
    if (problem || !w) return;
    setError('');
    setResult(null);
    try {
      const res = await request('GET', `/wearers/${encodeURIComponent(w.id)}/summaries/daily`, {
        query: { from, to, format: format === 'json' ? undefined : format }, accept: FORMATS[format].accept, as: 'response' });
      const text = await res.text();
      const name = dispositionName(res.headers.get('Content-Disposition'), `insoled-${w.id}-${from}-${to}.${FORMATS[format].ext}`);
      const blob = new Blob([text], { type: res.headers.get('Content-Type') ?? 'application/octet-stream' });
      const href = URL.createObjectURL(blob);
      const a = document.createElement('a');
      a.href = href; a.download = name; document.body.append(a); a.click(); a.remove();
      setTimeout(() => URL.revokeObjectURL(href), 60000);
      setResult({ name, bytes: blob.size, preview: text.split('\n').slice(0, 12).join('\n') });
    } catch (e) { setError(explain(e)); }
  };

  return html`<h1 tabindex="-1">Export</h1>
    <${ZoneNote} tz=${tz} now=${now} />
    <section class="panel" aria-labelledby="export-h">
      <h2 id="export-h">Daily summaries</h2>
      <form onSubmit=${run} class="inline-form" id="export-form">
        <label for="export-wearer">Wearer</label>
        <select id="export-wearer" value=${w?.id} onChange=${(e) => setWearerId(e.currentTarget.value)}>
          ${wearers.map((x) => html`<option value=${x.id}>${x.name ?? x.id} (${x.id})</option>`)}</select>
        <label for="export-from">From (local date)</label><input id="export-from" type="date" value=${from} max=${today} onChange=${(e) => setFrom(e.currentTarget.value)} />
        <label for="export-to">To (local date, included)</label><input id="export-to" type="date" value=${to} max=${today} onChange=${(e) => setTo(e.currentTarget.value)} />
        <label for="export-format">Format</label>
        <select id="export-format" value=${format} onChange=${(e) => setFormat(e.currentTarget.value)}>
          ${Object.entries(FORMATS).map(([k, f]) => html`<option value=${k}>${f.label}</option>`)}</select>
        <button type="submit" id="export-go" disabled=${!!problem || !w}>Download</button>
      </form>
      ${problem && html`<p class="error" role="alert">${problem}</p>`}
      <${ErrorNote} error=${error} />
      ${result && html`<p role="status" id="export-done">Saved <strong>${result.name}</strong> (${result.bytes.toLocaleString('en-GB')} bytes). First lines:</p>
        <pre class="preview" tabindex="0">${result.preview}</pre>`}
    </section>
    ${session.role === 'admin' && html`<${TokenForm} session=${session} />`}`;
}
