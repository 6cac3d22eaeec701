// Admin: users (add, remove, reset a password), API tokens (revoke) and the access log. The
// server refuses all of it to clinicians (403); the page says so instead of showing empty tables.
import { useState } from 'preact/hooks';
import { html } from '../ui/html.js';
import { get, listOf, request, explain } from '../api.js';
import { usePoll, useNow } from '../ui/hooks.js';
import { ErrorNote, Loading } from '../ui/common.js';
import { localDate, localTime } from '../lib/time.js';

const browserZone = Intl.DateTimeFormat().resolvedOptions().timeZone || 'UTC';
const when = (t_s) => (t_s ? `${localDate(t_s, browserZone)} ${localTime(t_s, browserZone, { seconds: true })}` : '–');

function Users({ onChange }) {
  const users = usePoll(async () => listOf(await get('/users'), 'users'), []);
  const [error, setError] = useState('');
  const [done, setDone] = useState('');
  const act = async (what, fn) => {
    setError(''); setDone('');
    try { await fn(); setDone(what); users.reload(); onChange?.(); } catch (e) { setError(explain(e)); }
  };
  const add = (ev) => {
    ev.preventDefault();
    const form = ev.currentTarget, f = new FormData(form);
    act(`User ${f.get('name')} added.`, async () => {
      await request('POST', '/users', { body: { name: String(f.get('name')), role: String(f.get('role')), password: String(f.get('password')) } });
      form.reset();
    });
  };
  const reset = (name) => {
    const password = prompt(`New password for ${name} (at least 8 characters):`);
    if (password) act(`Password of ${name} reset.`, () => request('POST', `/users/${encodeURIComponent(name)}/password`, { body: { password } }));
  };
  const remove = (name) => {
    if (confirm(`Remove user ${name}? Their sessions and tokens end.`)) act(`User ${name} removed.`, () => request('DELETE', `/users/${encodeURIComponent(name)}`));
  };
  return html`<section class="panel" aria-labelledby="users-h"><h2 id="users-h">Users</h2>
    <${ErrorNote} error=${users.error || error} />
    ${done && html`<p role="status" class="notice">${done}</p>`}
    ${users.loading && html`<${Loading} what="users" />`}
    ${users.data && html`<div class="table-wrap"><table id="users-table"><thead><tr><th scope="col">Name</th><th scope="col">Role</th><th scope="col">Created (${browserZone})</th><th scope="col">Actions</th></tr></thead>
      <tbody>${users.data.map((u) => html`<tr><th scope="row">${u.name}</th><td>${u.role}</td><td>${when(u.created_t_s)}</td>
        <td><button type="button" onClick=${() => reset(u.name)}>Reset password</button> <button type="button" class="danger" onClick=${() => remove(u.name)}>Remove</button></td></tr>`)}</tbody></table></div>`}
    <form onSubmit=${add} class="inline-form" id="user-add">
      <label for="new-name">Name</label><input id="new-name" name="name" required pattern="[A-Za-z0-9_.\\-]{1,64}" />
      <label for="new-role">Role</label><select id="new-role" name="role"><option value="clinician">clinician</option><option value="admin">admin</option></select>
      <label for="new-password">Password</label><input id="new-password" name="password" type="password" required minlength="8" autocomplete="new-password" />
      <button type="submit">Add user</button>
    </form></section>`;
}

function Tokens() {
  const tokens = usePoll(async () => listOf(await get('/tokens'), 'tokens'), []);
  const [error, setError] = useState('');
  const revoke = async (id) => {
    if (!confirm(`Revoke token ${id}? Scripts using it stop working.`)) return;
    try { await request('DELETE', `/tokens/${encodeURIComponent(id)}`); tokens.reload(); } catch (e) { setError(explain(e)); }
  };
  return html`<section class="panel" aria-labelledby="tokens-h"><h2 id="tokens-h">API tokens</h2>
    <p class="small">New tokens are made on the <a href="#/export">export</a> page.</p>
    <${ErrorNote} error=${tokens.error || error} />
    ${tokens.data && tokens.data.length === 0 && html`<p class="muted">No API tokens yet.</p>`}
    ${tokens.data && tokens.data.length > 0 && html`<div class="table-wrap"><table id="tokens-table"><thead><tr><th scope="col">Id</th><th scope="col">User</th><th scope="col">Created (${browserZone})</th><th scope="col">Expires</th><th scope="col">Actions</th></tr></thead>
      <tbody>${tokens.data.map((t) => html`<tr><th scope="row">${t.id}</th><td>${t.user}</td><td>${when(t.created_t_s)}</td><td>${t.expires_t_s ? when(t.expires_t_s) : 'never'}</td>
        <td>${t.revoked_t_s ? `revoked ${when(t.revoked_t_s)}` : html`<button type="button" class="danger" onClick=${() => revoke(t.id)}>Revoke</button>`}</td></tr>`)}</tbody></table></div>`}
  </section>`;
}

function Audit() {
  const log = usePoll(async () => listOf(await get('/audit', { limit: 200 }), 'entries'), [], 15000);
  return html`<section class="panel wide" aria-labelledby="audit-h"><h2 id="audit-h">Access log (newest first, times ${browserZone})</h2>
    <${ErrorNote} error=${log.error} />
    ${log.data && html`<div class="table-wrap"><table id="audit-table"><thead><tr><th scope="col">When</th><th scope="col">Who</th><th scope="col">From</th><th scope="col">What</th><th scope="col">Wearer</th></tr></thead>
      <tbody>${log.data.map((a) => html`<tr><td>${when(a.t_s)}</td><td>${a.user || '–'}${a.token_id !== null && a.token_id !== undefined ? ` (token ${a.token_id})` : ''}</td><td>${a.remote_addr || '–'}</td><td>${a.action}${a.count > 1 ? ` ×${a.count}` : ''}</td><td>${a.wearer_id || '–'}</td></tr>`)}</tbody></table></div>`}
  </section>`;
}

export function AdminView({ session }) {
  useNow(60000);
  if (session.role !== 'admin') {
    return html`<h1 tabindex="-1">Admin</h1><p class="error" role="alert" id="admin-refused">Admins only: you are logged in as ${session.user} (${session.role}).</p>`;
  }
  return html`<h1 tabindex="-1">Admin</h1><${Users} /><${Tokens} /><${Audit} />`;
}
