// What the Chromium and the Firefox browser tests share: their users, the replayed recording, the
// daemon they drive, the axe-core rules. One definition each, so both browsers see the same page.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync, writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
import { daemon, insoled } from './daemon.mjs';
import { AXE_SOURCE } from './browser.mjs';

export const CLINICIAN = { name: 'clara', role: 'clinician', password: 'clinician-pass-1' };
export const ADMIN = { name: 'boss', role: 'admin', password: 'admin-pass-12345' };
// axe-core in the page (playwright's or puppeteer's: both evaluate(fn, arg)): no violation of
// the WCAG 2 A/AA rules, contrast included. `what` names the view in the failure.
export async function checkAxe(page, what) {
  await page.evaluate(AXE_SOURCE);
  const r = await page.evaluate((tags) => window.axe.run(document, { runOnly: { type: 'tag', values: tags } }),
    ['wcag2a', 'wcag2aa', 'wcag21aa']);
  const bad = r.violations.map((v) => `${v.id} (${v.impact}): ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join('; ')}`);
  assert.deepEqual(bad, [], `axe-core on ${what}`);
}

// Simulated trials joined into one recording of a few minutes (standing, walking, standing, ...).
export function makeRecording(dir) {
  const r = insoled(['simulate', 'trials', '--subjects', '1', '--trials', '6', '--out', dir]);
  assert.equal(r.status, 0, r.stderr);
  const files = readdirSync(dir, { recursive: true }).filter((f) => String(f).endsWith('.csv')).sort();
  assert.ok(files.length > 0, 'simulate trials wrote no recording');
  const out = [];
  let offset = 0, header = null;
  for (const f of files) {
    const lines = readFileSync(join(dir, String(f)), 'utf8').split('\n').filter(Boolean);
    const comments = lines.filter((l) => l.startsWith('#') && !/^# *start:/.test(l));
    const rows = lines.filter((l) => !l.startsWith('#'));
    if (!header) { header = rows[0]; out.push(...comments, header); }
    let last = 0;
    for (const row of rows.slice(1)) {
      const comma = row.indexOf(',');
      last = Number(row.slice(0, comma));
      out.push(`${(last + offset).toFixed(2)}${row.slice(comma)}`);
    }
    offset += last + 0.01;
  }
  const path = join(dir, 'joined.csv');
  writeFileSync(path, `${out.join('\n')}\n`);
  return { path, seconds: offset };
}

// A started `insoled run` replaying the joined recording at real speed, with CLINICIAN and ADMIN,
// the wearer in Europe/Berlin. stop() stops the daemon (bounded) and removes the recording.
export async function startReplayDaemon() {
  const recordings = mkdtempSync(join(tmpdir(), 'insoled-rec-'));
  const rec = makeRecording(recordings);
  const d = new daemon({
    users: [CLINICIAN, ADMIN],
    sets: ['source.kind=replay', `source.path=${rec.path}`, 'source.replay_speed=1',
      'wearer.time_zone=Europe/Berlin', 'wearer.name=Test wearer'],
  });
  const stop = d.stop.bind(d);
  d.stop = async () => { await stop(); rmSync(recordings, { recursive: true, force: true }); };
  await d.start();
  return d;
}

// In the page, once its wearers table is filled: the first view's time in ms from navigation start
// (the page's own "insoled:first-view" mark: the first frame painted with the table filled),
// with the navigation's split. Evaluated by page.evaluate (either driver).
export const firstViewMs = async () => {
  for (let i = 0; i < 200 && !performance.getEntriesByName('insoled:first-view').length; i++) await new Promise((r) => setTimeout(r, 10));
  const n = performance.getEntriesByType('navigation')[0];
  const res = (p) => performance.getEntriesByType('resource').find((e) => e.name.includes(p));
  return {
    first_view_ms: performance.getEntriesByName('insoled:first-view')[0]?.startTime ?? null,
    html_ms: n?.responseEnd, app_js_ms: res('/app.js')?.responseEnd, session_ms: res('/api/v1/session')?.responseEnd,
    wearers_ms: res('/api/v1/wearers')?.responseEnd,
  };
};
