// The REST client of the API (/api/v1, docs/api.md): same-origin, cookie session, CSRF token on every
// state-changing request, errors as api_error carrying the server's {"error", "detail"}.

export const API = '/api/v1';

export class api_error extends Error {
  // status: HTTP status (0 when the server could not be reached); retry_after_s from Retry-After.
  constructor(status, error, detail, retry_after_s = null) {
    super(detail ? `${error}: ${detail}` : error);
    this.status = status;
    this.error = error;
    this.detail = detail;
    this.retry_after_s = retry_after_s;
  }
}

let csrf = null;
// The CSRF token the session answer carried; sent as X-CSRF-Token.
export function setCsrf(token) { csrf = token || null; }

// Listeners for "the session ended" (a 401 on anything but the login itself).
const expiredListeners = new Set();
export function onSessionExpired(fn) { expiredListeners.add(fn); return () => expiredListeners.delete(fn); }

function url(path, query) {
  const u = new URL(API + path, location.origin);
  for (const [k, v] of Object.entries(query ?? {})) if (v !== undefined && v !== null && v !== '') u.searchParams.set(k, v);
  return u.pathname + u.search;
}

// One request. `as`: 'json' (default), 'text' or 'response' (the Response, for downloads).
export async function request(method, path, { query, body, accept, as = 'json', quiet401 = false } = {}) {
  const headers = { Accept: accept ?? 'application/json' };
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  if (method !== 'GET' && method !== 'HEAD' && csrf) headers['X-CSRF-Token'] = csrf;
  let res;
  try {
    res = await fetch(url(path, query), { method, headers, credentials: 'same-origin',
      body: body === undefined ? undefined : JSON.stringify(body) });
  } catch (e) {
    throw new api_error(0, 'unreachable', 'the server cannot be reached');
  }
  if (!res.ok) {
    let j = {};
    try { j = await res.json(); } catch { /* not JSON: keep the status text */ }
    const ra = Number(res.headers.get('Retry-After'));
    const err = new api_error(res.status, j.error ?? res.statusText ?? 'error', j.detail ?? '', Number.isFinite(ra) && ra > 0 ? ra : null);
    if (res.status === 401 && !quiet401) for (const fn of expiredListeners) fn(err);
    throw err;
  }
  if (as === 'response') return res;
  if (as === 'text') return res.text();
  if (res.status === 204) return null;
  return res.json();
}

export const get = (path, query, opts) => request('GET', path, { query, ...opts });

// All pages of a cursor-paginated list (`cursor` in, `next_cursor` out), at most
// max_pages pages. key: the list's field in each answer.
export async function getAll(path, query, key, max_pages = 50) {
  const out = [];
  let cursor;
  for (let i = 0; i < max_pages; i++) {
    const page = await get(path, { ...query, cursor });
    out.push(...(Array.isArray(page) ? page : page[key] ?? []));
    cursor = page.next_cursor;
    if (!cursor) break;
  }
  return out;
}

// The list in an answer that is either the list itself or {key: list}.
export const listOf = (answer, key) => (Array.isArray(answer) ? answer : answer?.[key] ?? []);

// Session: who is logged in ({user, role}) or null.
export async function currentSession() {
  try {
    const s = await request('GET', '/session', { quiet401: true });
    setCsrf(s.csrf_token ?? s.csrf);
    return s;
  } catch (e) {
    if (e.status === 401) return null;
    throw e;
  }
}

export async function login(user, password) {
  const s = await request('POST', '/session', { body: { user, password }, quiet401: true });
  setCsrf(s.csrf_token ?? s.csrf);
  return s;
}

export async function logout() {
  try { await request('DELETE', '/session', { quiet401: true }); } finally { setCsrf(null); }
}

// What a person reads for an error.
export function explain(e) {
  if (!(e instanceof api_error)) return String(e?.message ?? e);
  if (e.status === 0) return 'The server cannot be reached. Is insoled running?';
  if (e.status === 401) return 'Your session has ended: please log in again.';
  if (e.status === 403) return 'You are not allowed to see this (admins only).';
  if (e.status === 429) return `Too many requests: try again in ${e.retry_after_s ?? 'a few'} s.`;
  if (e.status === 503) return `Not available right now (${e.detail || 'the data store cannot be read'}): try again in a moment.`;
  return e.detail ? `${e.error}: ${e.detail}` : `${e.error} (HTTP ${e.status})`;
}
