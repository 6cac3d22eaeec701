import { test } from 'node:test';
import assert from 'node:assert/strict';
import { walkingAgainstWeek, flags, sortWearers, filterWearers } from '../src/lib/wearers.js';

const byHour = (perHour) => Array.from({ length: 24 }, () => perHour);

test('today is compared with the same hours of the valid days of the last week', () => {
  const week = [{ valid: true, walking_min_by_hour: byHour(2) }, { valid: true, walking_min_by_hour: byHour(4) },
    { valid: false, walking_min_by_hour: byHour(100) }];
  const c = walkingAgainstWeek({ walking_s: 15 * 60 }, week, 9);  // hours 0..9: 10 hours
  assert.equal(c.expected_min, 30);
  assert.equal(c.today_min, 15);
  assert.equal(c.ratio, 0.5);
  assert.deepEqual(walkingAgainstWeek(null, [], 9), { today_min: 0, expected_min: null, ratio: null });
});

test('link down and walking fallen below half are flagged', () => {
  assert.deepEqual(flags({ link: 'up' }), []);
  assert.deepEqual(flags({ link: 'down' }), ['link down']);
  assert.deepEqual(flags({ link: 'up', walking: { today_min: 4, expected_min: 20, ratio: 0.2 } }), ['walking fell']);
  assert.deepEqual(flags({ link: 'up', walking: { today_min: 1, expected_min: 5, ratio: 0.2 } }), []);
});

test('sorting and filtering', () => {
  const list = [{ name: 'b', id: '2', last_sample_t_s: 10, link: 'up' }, { name: 'A', id: '1', last_sample_t_s: 20, link: 'down' },
    { name: 'c', id: '3', group: 'patient', link: 'up' }];
  assert.deepEqual(sortWearers(list, 'name').map((w) => w.id), ['1', '2', '3']);
  assert.deepEqual(sortWearers(list, 'last_sample', 'desc').map((w) => w.id), ['1', '2', '3']);
  assert.deepEqual(sortWearers(list, 'last_sample', 'asc').map((w) => w.id), ['3', '2', '1']);
  assert.deepEqual(filterWearers(list, 'PAT').map((w) => w.id), ['3']);
  assert.deepEqual(filterWearers(list, '', true).map((w) => w.id), ['1']);
});
