import { test } from 'node:test';
import assert from 'node:assert/strict';
import { live_model, normalizeSample } from '../src/lib/live_model.js';
import { ring } from '../src/lib/ring.js';
import { reconnectDelay_ms } from '../src/lib/reconnect.js';

// The server's shape (docs/api.md, "Live stream").
const sample = (t_s, extra = {}) => ({ type: 'sample', t_s, force_n: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10], grf_n: 55,
  cop_l_m: { x: -0.15, y: 0.1 }, cop_r_m: { x: 0.15, y: 0.12 }, cop_m: { x: 0.01, y: 0.11 }, state: 'walking', probability: 0.9, ...extra });

test('the ring keeps the newest rows in age order', () => {
  const r = new ring(['a'], 3);
  for (let i = 1; i <= 5; i++) r.push({ a: i });
  assert.deepEqual(r.column('a'), [3, 4, 5]);
  assert.equal(r.last('a'), 5);
  assert.deepEqual(r.since('a', 4, []).a, [4, 5]);
});

test('samples are normalized; GRF defaults to the sum of the foot forces', () => {
  const s = normalizeSample(sample(1));
  assert.equal(s.grf_l_n, 15);
  assert.equal(s.grf_r_n, 40);
  assert.deepEqual(s.cop_l, { x_m: -0.15, y_m: 0.1 });
  assert.deepEqual(s.cop, { x_m: 0.01, y_m: 0.11 });
  assert.equal(normalizeSample(sample(1, { grf_l_n: 7 })).grf_l_n, 7);
  assert.equal(normalizeSample(sample(1, { cop_l_m: { x: null, y: null } })).cop_l, null);
  assert.equal(normalizeSample({ type: 'sample', t_s: 1, force_n: [1] }), null);
});

test('the strip chart holds the last 10 s and the traces the last 2 s', () => {
  const m = new live_model(25);
  for (let i = 0; i <= 25 * 30; i++) m.take(sample(i / 25));
  const [t] = m.strip();
  assert.equal(t.at(-1), 30);
  assert.ok(t[0] >= 20 && t[0] < 20.05);
  assert.equal(m.traces().l.length, 51);
});

test('replayed history after a reconnect is not stored twice, bad messages are counted', () => {
  const m = new live_model(25);
  m.take(sample(1)); m.take(sample(2)); m.take(sample(1.5));
  assert.deepEqual(m.samples.column('t_s'), [1, 2]);
  m.take({ type: 'nonsense' }); m.take(null);
  assert.equal(m.dropped, 2);
  m.take({ type: 'status', link: 'up' });
  assert.equal(m.status.link, 'up');
});

test('the history message fills the charts at once; a second one after a reconnect adds only what is new', () => {
  const m = new live_model(25);
  const ep = (t) => ({ type: 'episode', event: 'started', episode: { start_t_s: t, state: 'walking' } });
  assert.equal(m.take({ type: 'history', samples: [sample(1), sample(1.04), sample(1.08)], episodes: [ep(0.5)] }), 'history');
  assert.deepEqual(m.samples.column('t_s'), [1, 1.04, 1.08]);
  assert.equal(m.episodes.length, 1);
  m.take(sample(1.12));
  assert.equal(m.take({ type: 'history', samples: [sample(1.08), sample(1.12), sample(1.16)], episodes: [ep(0.5), ep(1.1)] }), 'history');
  assert.deepEqual(m.samples.column('t_s'), [1, 1.04, 1.08, 1.12, 1.16]);
  assert.deepEqual(m.episodes.map((e) => e.episode.start_t_s), [0.5, 1.1]);
  assert.equal(m.take({ type: 'history', samples: 'no' }), null);
  assert.equal(m.dropped, 1);
});

test('reconnect waits grow to 10 s and carry jitter', () => {
  assert.equal(reconnectDelay_ms(0, 0), 500);
  assert.equal(reconnectDelay_ms(3, 0), 4000);
  assert.equal(reconnectDelay_ms(20, 0), 10000);
  assert.equal(reconnectDelay_ms(0, 0.5), 550);
});
