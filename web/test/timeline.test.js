import { test } from 'node:test';
import assert from 'node:assert/strict';
import { daySegments, dayTotals, clipSegments } from '../src/lib/timeline.js';

const ep = (state, a, b, extra = {}) => ({ state, start_t_s: a, end_t_s: b, steps: 0, gap_s: 0, ...extra });

test('episodes become segments cut to the day', () => {
  const segs = daySegments([ep('standing', -100, 50), ep('walking', 50, 200)], [], 0, 1000, 2000);
  assert.deepEqual(segs.map((s) => [s.kind, s.start, s.end]), [['standing', 0, 50], ['walking', 50, 200]]);
});

test('a link gap is drawn as a gap, even inside an episode, and not counted as activity', () => {
  const e = ep('walking', 100, 400, { gap_s: 100, steps: 200 });
  const segs = daySegments([e], [{ start_t_s: 200, end_t_s: 300 }], 0, 1000, 2000);
  assert.deepEqual(segs.map((s) => [s.kind, s.start, s.end]), [['walking', 100, 200], ['gap', 200, 300], ['walking', 300, 400]]);
  const t = dayTotals(segs, 0, 1000);
  assert.equal(t.walking_s, 200);
  assert.equal(t.gap_s, 100);
  assert.equal(t.coverage_s, 200);
  assert.equal(t.walking_bouts, 1);
  assert.equal(t.steps, 200);
});

test('the episode in progress grows to now, and nothing is drawn after now', () => {
  const e = ep('walking', 500, 595, { in_progress: true });
  assert.deepEqual(daySegments([e], [], 0, 1000, 600).map((s) => [s.start, s.end]), [[500, 600]]);
  const late = ep('walking', 500, 995, { in_progress: true });
  assert.deepEqual(daySegments([late], [], 0, 1000, 1005).map((s) => [s.start, s.end]), [[500, 1000]]);
  // A silent link: the episode in progress stops at its last sample, not at now.
  assert.deepEqual(daySegments([e], [], 0, 1000, 900).map((s) => [s.start, s.end]), [[500, 595]]);
  const closed = ep('standing', 0, 900);
  assert.deepEqual(daySegments([closed], [], 0, 1000, 300).map((s) => [s.start, s.end]), [[0, 300]]);
});

test('an episode crossing midnight counts its steps in proportion and its bout on its first day', () => {
  const e = ep('walking', -100, 100, { steps: 100 });
  const segs = daySegments([e], [], 0, 1000, 2000);
  const t = dayTotals(segs, 0, 1000);
  assert.equal(t.steps, 50);
  assert.equal(t.walking_bouts, 0);
  assert.equal(t.walking_s, 100);
});

test('overlapping episodes from the API never overlap on the page', () => {
  const segs = daySegments([ep('standing', 0, 100), ep('walking', 80, 150)], [], 0, 1000, 2000);
  assert.deepEqual(segs.map((s) => [s.kind, s.start, s.end]), [['standing', 0, 100], ['walking', 100, 150]]);
});

test('a part of the day shows the segments cut to it, keeping their episodes', () => {
  const e = ep('walking', 100, 400);
  const segs = daySegments([ep('standing', 0, 100), e], [], 0, 1000, 2000);
  const part = clipSegments(segs, 50, 200);
  assert.deepEqual(part.map((s) => [s.kind, s.start, s.end]), [['standing', 50, 100], ['walking', 100, 200]]);
  assert.equal(part[1].episode, e);
  assert.deepEqual(clipSegments(segs, 500, 600), []);
});
