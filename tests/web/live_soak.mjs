// The live view's budgets over a long stream (BENCHMARKS.md, "Dashboard"): frame durations at the
// stream's 25 Hz and the page's JS heap after a forced garbage collection, once a minute.
// Not part of ctest (it runs for minutes). Usage:
//   node tests/web/live_soak.mjs [MINUTES]        (default 10; needs build/server/insoled, web/dist)
import { daemon } from './daemon.mjs';
import { launch } from './browser.mjs';

const minutes = Number(process.argv[2] ?? 10);
const user = { name: 'soak', role: 'admin', password: 'soak-password-1' };
const d = new daemon({ users: [user] });
await d.start();
const b = await launch();
try {
  const page = b.context.pages()[0] ?? await b.context.newPage();
  await page.goto(`${d.url}/`);
  await page.fill('#user', user.name);
  await page.fill('#password', user.password);
  await page.click('button[type=submit]');
  await page.waitForSelector('#wearers-table tbody tr a');
  await page.click('#wearers-table tbody tr a');
  await page.waitForFunction(() => window.__insoledLive?.frames > 25, null, { timeout: 60000 });
  const cdp = await b.context.newCDPSession(page);
  await cdp.send('Performance.enable');
  const heap = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    const m = await cdp.send('Performance.getMetrics');
    return m.metrics.find((x) => x.name === 'JSHeapUsedSize').value / 1e6;
  };
  const rows = [];
  for (let i = 0; i <= minutes; i++) {
    if (i > 0) await page.waitForTimeout(60000);  // the soak's own clock: one reading a minute
    const f = await page.evaluate(() => {
      const s = window.__insoledLive, n = Math.min(s.frames, s.durations_ms.length);
      const v = Array.from(s.durations_ms.slice(0, n)).sort((a, b) => a - b);
      const out = { frames: s.frames, p50_ms: v[Math.floor(n * 0.5)], p99_ms: v[Math.floor(n * 0.99)], max_ms: v[n - 1] };
      s.frames = 0; s.durations_ms.fill(0);
      return out;
    });
    rows.push({ minute: i, heap_mb: Number((await heap()).toFixed(2)), ...f });
    console.log(JSON.stringify(rows.at(-1)));
  }
} finally {
  await b.close();
  await d.stop();
}
