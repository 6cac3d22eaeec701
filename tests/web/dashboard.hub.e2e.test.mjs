// The wearers view at hub scale: Debian's Chromium (playwright-core) against a real `insoled hub`
// on a real PostgreSQL (postgres.mjs, a cluster of its own) holding 243 wearers, more than two
// pages of the view's 100: the server's paging and sorting, the filter over every page, the
// flagged wearers (link down, walking fell) first and marked, a wearer far down the list opened
// by its address.
//
// Why the hub and not a home daemon: `insoled run` holds exactly one wearer (its own), the hub
// holds any number, through the same GET /wearers code (server/http/wearer_routes.cpp) over its
// PostgreSQL store. The wearers whose data the test checks come in by the real paths: `insoled
// hub wearer add`, a device token, POST /api/v1/ingest with 13 days of summaries and a status.
// The 240 others (no summaries, a status each) are one INSERT through psql: 240 starts of the
// insoled binary would take about 30 s here and test nothing more.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { daemon, insoled, SOURCE_DIR } from './daemon.mjs';
import { launch } from './browser.mjs';
import { checkAxe, firstViewMs } from './fixture.mjs';
import { postgres } from './postgres.mjs';

const ADMIN = { name: 'boss', role: 'admin', password: 'admin-pass-12345' };
const SHOTS = join(SOURCE_DIR, 'docs/screenshots');
const OUT = join(SOURCE_DIR, 'tests/web/output');
const FILLERS = 240;
const TOTAL = FILLERS + 3;
const measured = {};
let pg, hub, browser, page, url;

const localDate = (t_s, tz) => new Intl.DateTimeFormat('en-CA', { timeZone: tz, year: 'numeric', month: '2-digit', day: '2-digit' }).format(new Date(t_s * 1000));
function addDays(date, n) {
  const d = new Date(`${date}T12:00:00Z`);
  d.setUTCDate(d.getUTCDate() + n);
  return d.toISOString().slice(0, 10);
}

// A valid day with `walking_s` of walking, every field the ingest protocol wants (docs/hub.md).
function summary(date, tz, walking_s) {
  const byHour = Array.from({ length: 24 }, (_, h) => (h >= 8 && h < 18 ? walking_s / 600 : 0));
  return { date, tz, coverage_s: 50000, valid: true, walking_s, standing_s: 20000, off_feet_s: 30000 - walking_s,
    walking_bouts: 40, bouts_lt10s: 10, bouts_10_30s: 20, bouts_30_60s: 6, bouts_ge60s: 4, bout_median_s: 20,
    bout_p90_s: 70, bout_longest_s: 300, steps: Math.round(walking_s * 1.7), cadence_spm: 102, sit_to_stand: 12,
    walking_min_by_hour: byHour };
}

// A wearer added by the CLI, with 13 days of summaries (baseline today-13..-7, week today-6..-1)
// and a status posted to /ingest with its device token.
async function homeWearer(db, id, name, { baseline_s, week_s, link }) {
  const tz = 'Europe/Berlin';
  let r = insoled(['hub', 'wearer', 'add', id, '--name', name, '--group', 'patient', '--tz', tz, '--height', '1.64', '--set', `hub.database_url=${db}`]);
  assert.equal(r.status, 0, r.stderr);
  r = insoled(['hub', 'device-token', id, '--set', `hub.database_url=${db}`]);
  assert.equal(r.status, 0, r.stderr);
  const token = r.stdout.trim().split('\n').at(-1);
  const now = Date.now() / 1000, today = localDate(now, tz);
  const items = [];
  for (let i = 13; i >= 1; i--) items.push({ id: 14 - i, summary: summary(addDays(today, -i), tz, i >= 7 ? baseline_s : week_s) });
  const res = await fetch(`${url}/api/v1/ingest`, {
    method: 'POST', headers: { Authorization: `Bearer ${token}`, 'Content-Type': 'application/json' },
    body: JSON.stringify({ sent_t_s: now, items, status: { link: { state: link }, current: { state: 'standing', t_s: now - 1 } } }),
  });
  const body = await res.json();
  assert.equal(res.status, 200, JSON.stringify(body));
  assert.equal(body.stored.length, 13, JSON.stringify(body));
}

before(async () => {
  pg = await new postgres().start();
  pg.sql('postgres', 'CREATE DATABASE hubweb');
  const db = pg.url('hubweb');
  hub = new daemon({ hub: db, users: [ADMIN] });
  url = await hub.start();
  await homeWearer(db, 'anna-fell', 'Anna Fell', { baseline_s: 3600, week_s: 900, link: 'up' });
  await homeWearer(db, 'bert-steady', 'Bert Steady', { baseline_s: 3600, week_s: 3600, link: 'up' });
  await homeWearer(db, 'cora-down', 'Cora Down', { baseline_s: 3600, week_s: 3600, link: 'down' });
  // The others: no summaries; a fresh status each, the link down for every 50th.
  pg.sql('hubweb', `INSERT INTO wearers (id, name, group_name, tz, height_m, device, created_t_s)
    SELECT 'w-' || lpad(i::text, 3, '0'), 'Wearer ' || lpad(i::text, 3, '0'), 'healthy', 'UTC', 1.7, '', extract(epoch from now())
    FROM generate_series(1, ${FILLERS}) AS i;
    INSERT INTO wearer_status (wearer_id, received_t_s, sent_t_s, link, state, last_sample_t_s, status)
    SELECT 'w-' || lpad(i::text, 3, '0'), extract(epoch from now()), extract(epoch from now()),
      CASE WHEN i % 50 = 0 THEN 'down' ELSE 'up' END, 'off_feet', extract(epoch from now()) - 2, '{}'::jsonb
    FROM generate_series(1, ${FILLERS}) AS i;`);
  browser = await launch();
  page = browser.context.pages()[0] ?? await browser.context.newPage();
});

after(async () => {
  await browser?.close();
  await hub?.stop();
  await pg?.stop();
  mkdirSync(OUT, { recursive: true });
  writeFileSync(join(OUT, 'measurements-hub.json'), `${JSON.stringify(measured, null, 2)}\n`);
  console.log(`measurements (hub): ${JSON.stringify(measured)}`);
});

const apiIds = (query) => page.evaluate(async (q) => (await (await fetch(`/api/v1/wearers?${q}`)).json()).wearers.map((w) => w.id), query);
// The ids of page `n` (0-based) of a query, following the server's opaque cursors from the first page.
const apiPageIds = (query, n) => page.evaluate(async ([q, k]) => {
  let cursor = '';
  for (let i = 0; ; ++i) {
    const answer = await (await fetch(`/api/v1/wearers?${q}${cursor ? `&cursor=${encodeURIComponent(cursor)}` : ''}`)).json();
    if (i === k) return answer.wearers.map((w) => w.id);
    cursor = answer.next_cursor;
  }
}, [query, n]);
const shownIds = () => page.evaluate(() => [...document.querySelectorAll('#wearers-table tbody tr')].map((r) => r.dataset.wearer));
const range = () => page.textContent('#page-range-top');

test('hub: the admin sees the first page of 100 of 243 wearers, the largest fall first and flagged', async () => {
  await page.goto(`${url}/`);
  await page.fill('#user', ADMIN.name);
  await page.fill('#password', ADMIN.password);
  await page.click('button[type=submit]');
  await page.waitForSelector('#wearers-table tbody tr');
  assert.equal(await page.locator('#wearers-table tbody tr').count(), 100);
  assert.equal(await range(), `1–100 of ${TOTAL}`);
  // The server's order, unchanged: the week against the baseline, ascending, missing last.
  assert.deepEqual(await shownIds(), await apiIds('limit=100&sort=week_vs_baseline'));
  const first = page.locator('#wearers-table tbody tr').first();
  assert.equal(await first.getAttribute('data-wearer'), 'anna-fell');
  assert.match(await first.getAttribute('data-flags'), /walking fell/);
  assert.match(await first.getAttribute('class'), /flagged/);
  assert.match(await first.textContent(), /-75 %/);
  assert.match(await page.locator('tr[data-wearer="cora-down"]').getAttribute('data-flags'), /link down/);
  assert.equal(await page.locator('tr[data-wearer="bert-steady"]').getAttribute('data-flags'), '');
  await shot('wearers-hub');
  await axe('the wearers view at hub scale');
  // First view of this page from a fresh tab (the hub's query over 243 wearers).
  const fresh = await browser.context.newPage();
  await fresh.goto(`${url}/#/wearers`);
  await fresh.waitForSelector('#wearers-table tbody tr');
  measured.hub_first_view = await fresh.evaluate(firstViewMs);
  await fresh.close();
});

test('hub: the pages follow the server\'s cursors to the last and back', async () => {
  await page.click('#page-next-top');
  await page.waitForFunction((t) => document.querySelector('#page-range-top')?.textContent === `101–200 of ${t}`, TOTAL);
  assert.deepEqual(await shownIds(), await apiPageIds('limit=100&sort=week_vs_baseline', 1));
  await page.click('#page-next-top');
  await page.waitForFunction((t) => document.querySelector('#page-range-top')?.textContent === `201–${t} of ${t}`, TOTAL);
  assert.equal(await page.locator('#wearers-table tbody tr').count(), TOTAL - 200);
  assert.ok(await page.locator('#page-next-top').isDisabled());
  await page.click('#page-prev-top');
  await page.waitForFunction((t) => document.querySelector('#page-range-top')?.textContent === `101–200 of ${t}`, TOTAL);
});

test('hub: sorting by a column asks the server, from the first page', async () => {
  await page.click('button.sort[data-sort=name]');
  await page.waitForFunction(() => document.querySelector('#wearers-table tbody tr')?.dataset.wearer === 'anna-fell'
    && document.querySelector('#page-range-top')?.textContent.startsWith('1–100'));
  assert.deepEqual(await shownIds(), await apiIds('limit=100&sort=name'));
  await page.click('button.sort[data-sort=name]');  // descending
  await page.waitForFunction(() => document.querySelector('#wearers-table tbody tr')?.dataset.wearer === 'w-240');
  assert.deepEqual(await shownIds(), await apiIds('limit=100&sort=-name'));
  assert.equal(await page.getAttribute('th[aria-sort]', 'aria-sort'), 'descending');
});

test('hub: the filters cover every page, not only the one shown', async () => {
  await page.check('#only-flagged');
  // Anna (walking fell), Cora and every 50th other (link down): 2 + 4.
  await page.waitForFunction(() => document.querySelector('#wearers-table')?.dataset.total === '6');
  const flagged = (await shownIds()).sort();
  assert.deepEqual(flagged, ['anna-fell', 'cora-down', 'w-050', 'w-100', 'w-150', 'w-200']);
  await page.uncheck('#only-flagged');
  await page.fill('#filter', 'wearer 2');
  await page.waitForFunction(() => document.querySelector('#wearers-table')?.dataset.total === '41');
  assert.ok((await shownIds()).every((id) => /^w-2\d\d$/.test(id)));
  await page.fill('#filter', '');
  await page.waitForFunction((t) => document.querySelector('#wearers-table')?.dataset.total === String(t), TOTAL);
});

test('hub: a wearer far down the list opened by its address has its name and zone', async () => {
  await page.goto(`${url}/#/w/w-240/history`);
  await page.waitForFunction(() => /Wearer 240/.test(document.querySelector('main h1')?.textContent ?? ''));
  await page.waitForSelector('#history-table tbody tr');
  await page.goto(`${url}/#/w/anna-fell/history`);
  await page.waitForFunction(() => /Anna Fell/.test(document.querySelector('main h1')?.textContent ?? ''));
  await page.waitForSelector('#history-table tbody tr');
  assert.match(await page.textContent('main'), /Europe\/Berlin/);
});

async function shot(name) {
  mkdirSync(SHOTS, { recursive: true });
  await page.screenshot({ path: join(SHOTS, `${name}.png`), fullPage: false });
}

const axe = (what) => checkAxe(page, what);
