import { test } from 'node:test';
import assert from 'node:assert/strict';
import { flags, fell, sortParam, matches, changePercent, weekBars } from '../src/lib/wearers.js';

// Rows as GET /api/v1/wearers gives them (docs/api.md).
const row = (extra = {}) => ({ id: 'w1', name: 'Anna K.', group: 'patient', link: 'up', status_age_s: null,
  walking_today_s: 600, week_walking_s: 3000, baseline_walking_s: 3600, week_vs_baseline: 3000 / 3600, ...extra });

test('link down, stale home status and a week below half of the baseline are flagged', () => {
  assert.deepEqual(flags(row()), []);
  assert.deepEqual(flags(row({ link: 'down' })), ['link down']);
  assert.deepEqual(flags(row({ link: 'unknown' })), ['link down']);
  assert.deepEqual(flags(row({ status_age_s: 30 })), []);
  assert.deepEqual(flags(row({ link: 'up', status_age_s: 600 })), ['no news']);
  assert.deepEqual(flags(row({ week_walking_s: 1000, week_vs_baseline: 1000 / 3600 })), ['walking fell']);
  assert.deepEqual(flags(row({ link: 'down', week_vs_baseline: 0.1 })), ['link down', 'walking fell']);
});

test('a fall needs a baseline of at least 10 min a day and a ratio', () => {
  assert.equal(fell(row({ baseline_walking_s: 300, week_vs_baseline: 0.1 })), false);
  assert.equal(fell(row({ baseline_walking_s: null, week_vs_baseline: null })), false);
  assert.equal(fell(row({ week_vs_baseline: 0.49 })), true);
  assert.equal(fell(row({ week_vs_baseline: 0.5 })), false);
});

test('sort columns map to the server\'s sort keys, descending with a leading -', () => {
  assert.equal(sortParam('week', 'asc'), 'week_vs_baseline');
  assert.equal(sortParam('week', 'desc'), '-week_vs_baseline');
  assert.equal(sortParam('last_sample', 'desc'), '-last_sample');
  assert.equal(sortParam('invalid_days', 'asc'), 'invalid_days');
  assert.equal(sortParam('no such column', 'asc'), 'name');
});

test('the filter matches name, id or group in any case, and flags', () => {
  assert.ok(matches(row(), 'anna'));
  assert.ok(matches(row(), 'PAT'));
  assert.ok(matches(row(), ' w1 '));
  assert.ok(!matches(row(), 'bob'));
  assert.ok(!matches(row(), '', true));
  assert.ok(matches(row({ link: 'down' }), 'anna', true));
});

test('the change against the baseline and the week\'s bars', () => {
  assert.equal(changePercent(0.6), -40);
  assert.equal(changePercent(1.25), 25);
  assert.equal(changePercent(null), null);
  const bars = weekBars(row({ baseline_walking_s: 1200, last_7d: [{ date: '2026-12-10', walking_s: 600, valid: true },
    { date: '2026-12-11', walking_s: null, valid: false }, { date: '2026-12-12', walking_s: 2400, valid: true }] }));
  assert.deepEqual(bars.map((b) => b.h), [0.25, 0, 1]);
  assert.deepEqual(bars.map((b) => b.valid), [true, false, true]);
  assert.deepEqual(weekBars({}), []);
});
