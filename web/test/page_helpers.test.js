import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseRoute, wearerLink } from '../src/lib/route.js';
import { dispositionName, rangeProblem } from '../src/lib/download.js';
import { flatStatus, lagText, mergeStatus } from '../src/lib/status.js';

test('routes', () => {
  assert.deepEqual(parseRoute('#/w/abc%2F1/live'), { view: 'live', wearer: 'abc/1' });
  assert.deepEqual(parseRoute(wearerLink('a b', 'today')), { view: 'today', wearer: 'a b' });
  assert.deepEqual(parseRoute('#/admin'), { view: 'admin' });
  assert.deepEqual(parseRoute(''), { view: 'wearers' });
  assert.deepEqual(parseRoute('#/w/%E0%A4%A/live'), { view: 'live', wearer: '%E0%A4%A' });
  assert.deepEqual(parseRoute('#/w/x/nonsense'), { view: 'wearers' });
});

test('download names and date ranges', () => {
  assert.equal(dispositionName('attachment; filename="insoled-w1-2026.csv"', 'x'), 'insoled-w1-2026.csv');
  assert.equal(dispositionName(null, 'fallback.csv'), 'fallback.csv');
  assert.equal(rangeProblem('2026-12-10', '2026-12-01', '2026-12-16'), 'The first date is after the last.');
  assert.equal(rangeProblem('2026-12-10', '2026-12-17', '2026-12-16'), 'The last date is in the future.');
  assert.equal(rangeProblem('2026-12-10', '2026-12-16', '2026-12-16'), '');
});

test('status from REST and stream merge, the stream winning', () => {
  const rest = { link: { state: 'up', source: 'simulator', counters: { lost_samples: 3 } }, current: { state: 'standing', probability: 0.9, t_s: 5 }, method: 'ann', lag_s: 0.69, max_lag_s: 2.79 };
  const s = flatStatus(rest);
  assert.equal(s.link_up, true);
  assert.equal(s.lost_samples, 3);
  assert.equal(s.lag_s, 0.69);
  assert.equal(s.state, 'standing');
  assert.equal(s.last_sample_t_s, 5);
  const m = mergeStatus(rest, { type: 'status', link: 'down', counters: { lost_samples: 5 } });
  assert.equal(m.link_up, false);
  assert.equal(m.lost_samples, 5);
  assert.equal(m.method, 'ann');
  assert.equal(m.max_lag_s, 2.79, 'the stream has no max_lag_s: the REST answer\'s stays');
  assert.equal(flatStatus(null), null);
});

test('the lag reads as the usual one, with the longest when the step veto can hold a pause', () => {
  const s = (x) => (x === null ? '–' : `${x.toFixed(2)} s`);
  assert.equal(lagText({ lag_s: 0.69, max_lag_s: 2.79 }, s), '0.69 s, up to 2.79 s at a pause');
  assert.equal(lagText({ lag_s: 0.69, max_lag_s: 0.69 }, s), '0.69 s');
  assert.equal(lagText({ lag_s: 0.69, max_lag_s: null }, s), '0.69 s');
  assert.equal(lagText({ lag_s: null, max_lag_s: null }, s), '–');
});
