import { test } from 'node:test';
import assert from 'node:assert/strict';
import { historyRows, averages, chartSeries, exclusionReason } from '../src/lib/history.js';

const day = (date, valid, walking_min, steps, extra = {}) => ({ date, valid, walking_s: walking_min * 60, steps,
  walking_bouts: 10, coverage_s: valid ? 12 * 3600 : 2 * 3600, cadence_spm: walking_min ? steps / walking_min : 0, ...extra });

test('every date of the range gets a row, missing ones marked', () => {
  const rows = historyRows([day('2026-12-14', true, 60, 6000)], '2026-12-13', '2026-12-15');
  assert.deepEqual(rows.map((r) => [r.date, !!r.missing]), [['2026-12-13', true], ['2026-12-14', false], ['2026-12-15', true]]);
});

test('days that are not valid, and today partial day, stay out of averages', () => {
  const rows = [day('2026-12-13', true, 60, 6000), day('2026-12-14', false, 5, 100),
    day('2026-12-15', true, 30, 3000), day('2026-12-16', true, 2, 50, { partial: true })];
  const a = averages(rows);
  assert.equal(a.days, 2);
  assert.equal(a.walking_min, 45);
  assert.equal(a.steps, 4500);
  assert.equal(a.cadence_spm, 100);
  assert.equal(exclusionReason(rows[1]), 'worn less than 10 h');
  assert.equal(exclusionReason(rows[3]), 'today, still in progress');
  assert.equal(exclusionReason(rows[0]), '');
  assert.deepEqual(averages([day('2026-12-14', false, 5, 100)]), { days: 0, walking_min: null, steps: null, bouts: null, cadence_spm: null });
});

test('chart series split counting days from the others', () => {
  const s = chartSeries([day('2026-12-13', true, 60, 6000), day('2026-12-14', false, 5, 100), { date: '2026-12-15', missing: true, valid: false }]);
  assert.deepEqual(s.walkValid, [60, null, null]);
  assert.deepEqual(s.walkOther, [null, 5, null]);
  assert.deepEqual(s.steps, [6000, 100, null]);
  assert.equal(s.x[1] - s.x[0], 86400);
});
