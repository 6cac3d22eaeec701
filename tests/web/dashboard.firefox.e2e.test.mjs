// The dashboard in Firefox: Debian's firefox-esr driven by puppeteer-core over WebDriver BiDi
// (browser.mjs says why and how) against a real `insoled run` replaying the same recording as the
// Chromium tests (fixture.mjs). A named subset of dashboard.e2e.test.mjs, the part where the two
// engines can differ: login (wrong password, then right) and logout, every view rendering with
// its data, keyboard focus (Tab to the timeline's marks), axe-core on every view, the live view
// following the 25 Hz stream and reconnecting, and no CSP violation nor page error. Left to the
// Chromium run: the downloads (the files are the server's, not the engine's), the FHIR
// validation, the admin's user form and token. Screenshots go to tests/web/output/firefox/ (the
// ones in docs/ are Chromium's); figures to tests/web/output/measurements-firefox.json.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { waitFor, SOURCE_DIR } from './daemon.mjs';
import { launchFirefox } from './browser.mjs';
import { CLINICIAN, ADMIN, checkAxe, startReplayDaemon, firstViewMs } from './fixture.mjs';

const OUT = join(SOURCE_DIR, 'tests/web/output');
const SHOTS = join(OUT, 'firefox');
const measured = { browser: null };
const problems = [];  // CSP violations, console errors and page errors seen

let d, ff, page;

// Each document reports its own CSP violations on the console, where the listener below reads them.
const REPORT_CSP = () => document.addEventListener('securitypolicyviolation', (e) =>
  console.error(`Refused by Content Security Policy: ${e.violatedDirective} ${e.blockedURI}`));

async function shot(name) {
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: join(SHOTS, `${name}.png`), fullPage: true });
}

const axe = (what) => checkAxe(page, `${what} in Firefox`);

const text = (sel) => page.$eval(sel, (e) => e.textContent);
const until = (fn, timeout = 30000, ...args) => page.waitForFunction(fn, { timeout, polling: 100 }, ...args);
const pageFetch = (path) => page.evaluate(async (p) => {
  const r = await fetch(p, { headers: { Accept: 'application/json' } });
  return { status: r.status, text: await r.text() };
}, path);
const wearerId = () => page.evaluate(() => decodeURIComponent(location.hash.split('/')[2]));

async function login(user, password) {
  await page.locator('#user').fill(user);
  await page.locator('#password').fill(password);
  await page.click('button[type=submit]');
}

before(async () => {
  d = await startReplayDaemon();
  const t0 = Date.now();
  ff = await launchFirefox();
  measured.launch_ms = Date.now() - t0;
  measured.browser = await ff.browser.version();
  page = await ff.browser.newPage();  // brought to the front: browser.mjs says why
  await page.bringToFront();
  await page.evaluateOnNewDocument(REPORT_CSP);
  page.on('console', (m) => { if (m.type() === 'error' || /Content.Security.Policy|Refused/i.test(m.text())) problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
});

after(async () => {
  await ff?.close();
  await d?.stop();
  mkdirSync(OUT, { recursive: true });
  writeFileSync(join(OUT, 'measurements-firefox.json'), `${JSON.stringify(measured, null, 2)}\n`);
  console.log(`measurements (firefox): ${JSON.stringify(measured)}`);
});

test('Firefox: a wrong password is refused with a clear message', async () => {
  await page.goto(`${d.url}/`);
  await page.waitForSelector('#user');
  await login(CLINICIAN.name, 'not-the-password');
  await until(() => document.querySelector('#login-error')?.textContent.includes('Wrong user name or password'));
  assert.equal((await page.$$('#who')).length, 0);
  await shot('login');
  await axe('the login view');
});

test('Firefox: a clinician logs in and sees the wearers view with its data', async () => {
  await login(CLINICIAN.name, CLINICIAN.password);
  await page.waitForSelector('#wearers-table tbody tr');
  assert.match(await text('#who'), /clara \(clinician\)/);
  assert.match(await text('#wearers-table'), /Test wearer/);
  // First view from a fresh tab with the session cookie (as in the Chromium test).
  const fresh = await ff.browser.newPage();
  await fresh.goto(`${d.url}/#/wearers`);
  await fresh.waitForSelector('#wearers-table tbody tr');
  measured.first_view = await fresh.evaluate(firstViewMs);
  await fresh.close();
  await page.bringToFront();
  await shot('wearers');
  await axe('the wearers view');
});

test('Firefox: the live view follows the stream (standing, then walking) and reconnects', async () => {
  await page.click('#wearers-table tbody tr a');
  await page.waitForSelector('#state-badge');
  await until(() => document.querySelector('#stream-state')?.dataset.state === 'open', 15000);
  const first = await (await until(() => {
    const s = document.querySelector('#state-badge').dataset.state;
    return s === 'standing' || s === 'off_feet' ? s : null;
  }, 60000)).jsonValue();
  await until(() => document.querySelector('#state-badge').dataset.state === 'walking', 120000);
  assert.notEqual(first, 'walking');
  // Frames drawn while the stream runs, on the page's own Performance API clock.
  await page.evaluate(() => { window.__insoledLive.frames = 0; window.__insoledLive.durations_ms.fill(0); });
  const t0 = Date.now();
  await waitFor(() => page.evaluate(() => window.__insoledLive.frames >= 250), '250 live frames', 60000, 200);
  const stats = await page.evaluate(() => {
    const s = window.__insoledLive, n = Math.min(s.frames, s.durations_ms.length);
    const v = Array.from(s.durations_ms.slice(0, n)).sort((a, b) => a - b);
    return { frames: s.frames, p50: v[Math.floor(n * 0.5)], p99: v[Math.floor(n * 0.99)], max: v[n - 1] };
  });
  measured.live_frames = { ...stats, frames_per_s: (stats.frames * 1000) / (Date.now() - t0) };
  await shot('live');
  await axe('the live view');
  await page.evaluate(() => window.__insoledStream.ws.close(4000, 'test drops the socket'));
  await until(() => window.__insoledLive.reconnects >= 1 && document.querySelector('#stream-state').dataset.state === 'open', 20000);
});

test('Firefox: the today timeline draws the API\'s episodes, with details on keyboard focus', async () => {
  const id = await wearerId();
  await page.goto(`${d.url}/#/w/${encodeURIComponent(id)}/today`);
  await page.waitForSelector('#timeline');
  await until(() => document.querySelectorAll('#timeline rect.seg[data-episode-start]').length > 0);
  await waitFor(async () => {
    const today = await page.$eval('#day', (e) => e.value);
    const a = JSON.parse((await pageFetch(`/api/v1/wearers/${encodeURIComponent(id)}/episodes?from=${today}&to=${today}&limit=1000`)).text);
    const starts = [...new Set(a.episodes.map((e) => e.start_t_s))].sort();
    const drawn = await page.evaluate(() => [...new Set([...document.querySelectorAll('#timeline rect.seg')]
      .map((r) => r.dataset.episodeStart).filter(Boolean).map(Number))].sort());
    return JSON.stringify(starts) === JSON.stringify(drawn);
  }, 'the timeline to match the API', 30000, 500);
  // Keyboard: Tab from the view's heading reaches a timeline mark, whose details then show.
  await page.focus('main h1');
  let onMark = false;
  for (let i = 0; i < 40 && !onMark; i++) {
    await page.keyboard.press('Tab');
    onMark = await page.evaluate(() => document.activeElement?.matches?.('#timeline rect.seg') ?? false);
  }
  assert.ok(onMark, 'Tab reaches a timeline mark');
  await until(() => /(Walking|Standing|Off feet|No data).*\d\d:\d\d:\d\d/.test(document.querySelector('#segment-detail').textContent), 5000);
  // The arrow keys step to the next mark and its details.
  const before = await text('#segment-detail');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Home');
  await until((b) => document.querySelector('#segment-detail').textContent !== b || document.querySelectorAll('#timeline rect.seg').length === 1, 5000, before);
  await shot('today');
  await axe('the today view');
});

test('Firefox: history shows the last 7 days, today marked as not counting', async () => {
  const id = await wearerId();
  await page.goto(`${d.url}/#/w/${encodeURIComponent(id)}/history`);
  await page.waitForSelector('#history-table tbody tr');
  assert.equal((await page.$$('#history-table tbody tr')).length, 7);
  assert.match(await text('#history-table tbody tr:first-child'), /today, still in progress|no data/);
  await shot('history');
  await axe('the history view');
});

test('Firefox: the export view renders its form for the wearer', async () => {
  await page.goto(`${d.url}/#/export`);
  await page.waitForSelector('#export-form');
  assert.ok(await page.$eval('#export-wearer', (e) => e.value));
  assert.match(await page.$eval('#export-from', (e) => e.value), /^\d{4}-\d\d-\d\d$/);
  await shot('export');
  await axe('the export view');
});

test('Firefox: logout ends the session; an admin then sees the admin view', async () => {
  await page.click('#logout');
  await page.waitForSelector('#login-notice');
  assert.equal((await pageFetch('/api/v1/session')).status, 401);
  assert.equal((await pageFetch('/api/v1/wearers')).status, 401);
  await login(ADMIN.name, ADMIN.password);
  await page.waitForSelector('nav a[href="#/admin"]');
  await page.goto(`${d.url}/#/admin`);
  await page.waitForSelector('#users-table');
  assert.match(await text('#users-table'), /clara[\s\S]*clinician/);
  await page.waitForSelector('#audit-table tbody tr');
  await shot('admin');
  await axe('the admin view');
});

test('Firefox: no CSP violation, console error nor page error in any view', () => {
  assert.deepEqual(problems, []);
});
