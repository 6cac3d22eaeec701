import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as f from '../src/lib/format.js';

test('every number carries its unit', () => {
  assert.equal(f.newtons(12.345), '12.3 N');
  assert.equal(f.seconds(0.69), '0.69 s');
  assert.equal(f.minutes(754), '13 min');
  assert.equal(f.hours(36000), '10.0 h');
  assert.equal(f.steps(12345), '12,345 steps');
  assert.equal(f.cadence(104.4), '104 steps/min');
  assert.equal(f.percent(0.873), '87 %');
  assert.equal(f.centimetres(0.0321), '3.2 cm');
});

test('durations read naturally', () => {
  assert.equal(f.duration(45.4), '45 s');
  assert.equal(f.duration(119), '119 s');
  assert.equal(f.duration(12 * 60), '12 min');
  assert.equal(f.duration(3900), '1 h 05 min');
  assert.equal(f.ago(100, 130), '30 s ago');
  assert.equal(f.ago(undefined, 130), 'never');
});

test('missing values are a dash, not zero or NaN', () => {
  for (const fn of [f.newtons, f.seconds, f.minutes, f.percent, f.steps, f.duration]) {
    assert.equal(fn(undefined), f.MISSING);
    assert.equal(fn(NaN), f.MISSING);
  }
  assert.equal(f.duration(-1), f.MISSING);
});

test('state and method names', () => {
  assert.equal(f.stateLabel('off_feet'), 'Off feet');
  assert.equal(f.stateLabel('walking'), 'Walking');
  assert.equal(f.stateLabel(undefined), 'Unknown');
  assert.equal(f.methodLabel('ann'), 'ANN');
  assert.equal(f.methodLabel('cop_w'), 'COP_W');
});
