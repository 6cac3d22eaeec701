// The dashboard's hash routes. Pure.

// "#/w/ID/live" -> {view: 'live', wearer: 'ID'}; unknown -> wearers.
export function parseRoute(hash) {
  const parts = hash.replace(/^#\/?/, '').split('/').filter(Boolean).map((s) => { try { return decodeURIComponent(s); } catch { return s; } });
  if (parts[0] === 'w' && parts[1] && ['live', 'today', 'history'].includes(parts[2])) return { view: parts[2], wearer: parts[1] };
  if (['export', 'admin', 'wearers'].includes(parts[0])) return { view: parts[0] };
  return { view: 'wearers' };
}

// The address of a wearer's view.
export const wearerLink = (id, view) => `#/w/${encodeURIComponent(id)}/${view}`;
