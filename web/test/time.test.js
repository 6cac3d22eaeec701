import { test } from 'node:test';
import assert from 'node:assert/strict';
import { localDate, localTime, zoneOffsetMin, zoneLabel, isoInZone, addDays, dateRange, startOfDay,
  dayBounds, parseDate, isKnownZone } from '../src/lib/time.js';

const t = (iso) => Date.parse(iso) / 1000;

test('local date and time are the wearer zone, not the machine zone', () => {
  const x = t('2026-12-16T23:30:00Z');
  assert.equal(localDate(x, 'Europe/Berlin'), '2026-12-17');
  assert.equal(localTime(x, 'Europe/Berlin'), '00:30');
  assert.equal(localDate(x, 'America/New_York'), '2026-12-16');
  assert.equal(localTime(x, 'America/New_York', { seconds: true }), '18:30:00');
  assert.equal(localDate(x, 'UTC'), '2026-12-16');
});

test('offsets follow daylight saving time', () => {
  assert.equal(zoneOffsetMin(t('2026-01-15T12:00:00Z'), 'Europe/Berlin'), 60);
  assert.equal(zoneOffsetMin(t('2026-07-15T12:00:00Z'), 'Europe/Berlin'), 120);
  assert.equal(zoneOffsetMin(t('2026-07-15T12:00:00Z'), 'Asia/Kolkata'), 330);
  assert.equal(zoneLabel(t('2026-07-15T12:00:00Z'), 'America/New_York'), 'America/New_York, UTC-04:00');
  assert.equal(isoInZone(t('2026-12-16T07:00:00Z'), 'Europe/Berlin'), '2026-12-16T08:00:00+01:00');
});

test('a day is 24 h, 23 h on the spring-forward date and 25 h on the fall-back date', () => {
  const len = (d, tz) => { const [a, b] = dayBounds(d, tz); return (b - a) / 3600; };
  assert.equal(len('2026-12-16', 'Europe/Berlin'), 24);
  assert.equal(len('2026-03-29', 'Europe/Berlin'), 23);
  assert.equal(len('2026-10-25', 'Europe/Berlin'), 25);
  assert.equal(startOfDay('2026-12-16', 'Europe/Berlin'), t('2026-12-15T23:00:00Z'));
  assert.equal(startOfDay('2026-12-16', 'UTC'), t('2026-12-16T00:00:00Z'));
});

test('a day whose midnight does not exist starts at its first second', () => {
  // America/Santiago jumps from 00:00 to 01:00 on 2026-09-06.
  const s = startOfDay('2026-09-06', 'America/Santiago');
  assert.equal(localDate(s, 'America/Santiago'), '2026-09-06');
  assert.equal(localDate(s - 1, 'America/Santiago'), '2026-09-05');
  assert.equal(localTime(s, 'America/Santiago'), '01:00');
});

test('date arithmetic crosses months, years and leap days', () => {
  assert.equal(addDays('2026-12-31', 1), '2027-01-01');
  assert.equal(addDays('2028-03-01', -1), '2028-02-29');
  assert.deepEqual(dateRange('2026-12-30', '2027-01-02'), ['2026-12-30', '2026-12-31', '2027-01-01', '2027-01-02']);
  assert.equal(parseDate('2026-02-30'), null);
  assert.equal(parseDate('16.12.2026'), null);
  assert.throws(() => addDays('nonsense', 1), RangeError);
});

test('unknown zones are reported, not thrown at the caller', () => {
  assert.equal(isKnownZone('Europe/Berlin'), true);
  assert.equal(isKnownZone('Mars/Olympus'), false);
});
