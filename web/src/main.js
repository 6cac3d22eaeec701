// The dashboard's entry: session check, hash routes, the shell around every view.
import { render } from 'preact';
import { useEffect, useState } from 'preact/hooks';
import { html } from './ui/html.js';
import { currentSession, logout, onSessionExpired, explain, get } from './api.js';
import { LoginView } from './views/login.js';
import { WearersView, firstPageQuery } from './views/wearers.js';
import { rememberWearers, knownWearer, knownWearers, onlyWearer, onWearersChange, findWearer, prefetchPage } from './lib/known_wearers.js';
import { LiveView } from './views/live.js';
import { TodayView } from './views/today.js';
import { HistoryView } from './views/history.js';
import { ExportView } from './views/export.js';
import { AdminView } from './views/admin.js';
import { parseRoute, wearerLink } from './lib/route.js';
import { wallClock } from './lib/time.js';

function Nav({ route, session, onLogout }) {
  const here = (v, w) => (route.view === v && (!w || route.wearer === w) ? 'page' : undefined);
  const w = route.wearer ?? onlyWearer()?.id ?? null;
  const name = (w && knownWearer(w)?.name) ?? w;
  return html`<header class="top">
    <a class="brand" href="#/wearers">insoled</a>
    <nav aria-label="Views"><ul>
      <li><a href="#/wearers" aria-current=${here('wearers')}>Wearers</a></li>
      ${w && html`
        <li><a href=${wearerLink(w, 'live')} aria-current=${here('live', w)}>Live${name ? ` · ${name}` : ''}</a></li>
        <li><a href=${wearerLink(w, 'today')} aria-current=${here('today', w)}>Today</a></li>
        <li><a href=${wearerLink(w, 'history')} aria-current=${here('history', w)}>History</a></li>`}
      <li><a href="#/export" aria-current=${here('export')}>Export</a></li>
      ${session.role === 'admin' && html`<li><a href="#/admin" aria-current=${here('admin')}>Admin</a></li>`}
    </ul></nav>
    <div class="who"><span id="who">${session.user} (${session.role})</span>
      <button type="button" id="logout" onClick=${onLogout}>Log out</button></div>
  </header>`;
}

function App() {
  const [session, setSession] = useState(undefined);  // undefined: checking; null: logged out
  const [notice, setNotice] = useState('');
  const [route, setRoute] = useState(parseRoute(location.hash));
  const [, setSeen] = useState(0);  // re-render when known_wearers learns rows

  useEffect(() => {
    const onHash = () => setRoute(parseRoute(location.hash));
    addEventListener('hashchange', onHash);
    const off = onSessionExpired(() => { setSession(null); setNotice('Your session expired: please log in again.'); });
    firstSession.then(setSession, (e) => { setSession(null); setNotice(explain(e)); });
    return () => { removeEventListener('hashchange', onHash); off(); };
  }, []);

  useEffect(() => onWearersChange(() => setSeen((n) => n + 1)), []);

  // The wearers view loads its own pages; the other views need the first page (the export's
  // choice, the home's one wearer) and the row of the wearer they show (name, zone, height).
  useEffect(() => {
    if (!session) return;
    if (route.view !== 'wearers' && knownWearers().length === 0) {
      get('/wearers', { limit: 100 }).then((a) => rememberWearers(a.wearers, a.total), () => {});
    }
    if (route.wearer && !knownWearer(route.wearer)) findWearer(route.wearer).catch(() => {});
  }, [session, route.view, route.wearer]);

  useEffect(() => {  // move focus to the new view's heading, for keyboard and screen reader users
    document.querySelector('main h1')?.focus();
  }, [route.view, route.wearer, !!session]);

  if (session === undefined) return html`<main><p role="status">Checking the session…</p></main>`;
  if (!session) {
    return html`<${LoginView} notice=${notice} onLogin=${(s) => { setNotice(''); setSession(s); }} />`;
  }
  const onLogout = async () => {
    try { await logout(); } catch { /* the session is gone either way */ }
    setSession(null);
    setNotice('You have logged out.');
  };
  const wearer = (route.wearer && knownWearer(route.wearer)) || (route.wearer ? { id: route.wearer } : null);
  let view;
  switch (route.view) {
    case 'live': view = html`<${LiveView} wearer=${wearer} />`; break;
    case 'today': view = html`<${TodayView} wearer=${wearer} />`; break;
    case 'history': view = html`<${HistoryView} wearer=${wearer} />`; break;
    case 'export': view = html`<${ExportView} wearers=${knownWearers()} session=${session} />`; break;
    case 'admin': view = html`<${AdminView} session=${session} />`; break;
    default: view = html`<${WearersView} link=${wearerLink} />`;
  }
  return html`<${Nav} route=${route} session=${session} onLogout=${onLogout} />
    <main id="main" data-view=${route.view}>${view}</main>`;
}

// The first view within 1 s (BENCHMARKS.md): what it waited on, in a chain, was the script, then
// the session check (after the first render), then the wearers (after the session), then
// ICU's time-zone data (about 70 ms on the first zoned Intl formatter, when the table first
// drew a time). Now the session check and the first page go out together as the script runs (a
// 401 on the page, when logged out, is quiet: the session check shows the login), and the zone
// data loads while they are in flight.
const firstSession = currentSession();
if (parseRoute(location.hash).view === 'wearers') prefetchPage(firstPageQuery());
wallClock(0, 'UTC');
render(html`<${App} />`, document.getElementById('app'));
