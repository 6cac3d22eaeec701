// The wearers the page has seen (rows of GET /wearers), by id, for the views of one wearer (its
// name, zone and height) and the navigation, without asking for every wearer again. At the hub a
// wearer opened by its address and not seen yet is looked up page by page (findWearer).
// Not pure (one module-level map); every function any time.
import { get } from '../api.js';

const known = new Map();
let total = null;  // the last `total` the server gave, or null
const listeners = new Set();

// Remembers rows (and the list's total when known) and tells the listeners.
export function rememberWearers(rows, listTotal = undefined) {
  for (const w of rows ?? []) if (w && w.id) known.set(w.id, w);
  if (typeof listTotal === 'number') total = listTotal;
  for (const fn of listeners) fn();
}

export const knownWearer = (id) => known.get(id) ?? null;
export const knownWearers = () => [...known.values()];
// The one wearer of a server that holds exactly one (the home daemon), else null.
export const onlyWearer = () => (total === 1 && known.size === 1 ? [...known.values()][0] : null);
export function onWearersChange(fn) { listeners.add(fn); return () => listeners.delete(fn); }

// The row of wearer `id`: remembered, or read from the list 1,000 at a time (at most max_pages);
// null when the caller may not see it.
export async function findWearer(id, max_pages = 20) {
  if (known.has(id)) return known.get(id);
  let cursor;
  for (let i = 0; i < max_pages; i++) {
    const a = await get('/wearers', { limit: 1000, cursor });
    rememberWearers(a.wearers, a.total);
    if (known.has(id)) return known.get(id);
    cursor = a.next_cursor;
    if (!cursor) break;
  }
  return null;
}

// The first view's first page, asked for while the session is still being checked (one round
// trip less before the table): used once by the wearers view when its query is the same.
let early = null;
export function prefetchPage(query) {
  early = { key: JSON.stringify(query), answer: get('/wearers', query, { quiet401: true }).catch(() => null) };
}
export async function takePrefetched(query) {
  const e = early;
  early = null;
  if (!e || e.key !== JSON.stringify(query)) return null;
  return e.answer;
}
