import { test } from 'node:test';
import assert from 'node:assert/strict';
import { sensorPositions, footDimensions, insoleOutline, drawingBounds, fitToCanvas, dotRadius,
  forceColour } from '../src/lib/geometry.js';

test('sensor positions are those of PROTOCOL.md section 1', () => {
  const H = 1.7, s = sensorPositions(H), { length_m: l, width_m: w, hip_m: L } = footDimensions(H);
  assert.equal(s.length, 10);
  assert.deepEqual(s.map((x) => x.name).slice(0, 2), ['l_toe', 'l_met1']);
  const near = (a, b) => assert.ok(Math.abs(a - b) < 1e-12, `${a} != ${b}`);
  near(s[0].x_m, -0.191 * H * 0.5 + 0.25 * w); near(s[0].y_m, 0.85 * l);
  near(s[2].x_m, -0.191 * H * 0.5 - 0.25 * w); near(s[2].y_m, 0.64 * l);
  near(s[4].x_m, -L / 2); near(s[4].y_m, 0.15 * l);
  near(s[7].x_m, 0.191 * H * 0.5 + 0.25 * w); near(s[9].x_m, L / 2);
  // mirror images: left sensor i and right sensor i+5 at opposite x, same y
  for (let i = 0; i < 5; i++) { near(s[i].x_m, -s[i + 5].x_m); near(s[i].y_m, s[i + 5].y_m); }
});

test('every sensor lies inside the drawn outline and the drawing bounds', () => {
  const H = 1.6, b = drawingBounds(H);
  const inside = (poly, x, y) => {
    let c = false;
    for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
      const [a, d] = [poly[i], poly[j]];
      if ((a.y_m > y) !== (d.y_m > y) && x < ((d.x_m - a.x_m) * (y - a.y_m)) / (d.y_m - a.y_m) + a.x_m) c = !c;
    }
    return c;
  };
  for (const s of sensorPositions(H)) {
    assert.ok(inside(insoleOutline(s.foot, H), s.x_m, s.y_m), s.name);
    assert.ok(s.x_m > b.x0 && s.x_m < b.x1 && s.y_m > b.y0 && s.y_m < b.y1);
  }
});

test('the drawing keeps one scale for both axes and puts y up', () => {
  const b = { x0: -1, x1: 1, y0: 0, y1: 1 };
  const { scale_px_per_m, toPx } = fitToCanvas(b, 400, 400);
  assert.equal(scale_px_per_m, 200);
  assert.deepEqual(toPx(-1, 0), [0, 300]);
  assert.deepEqual(toPx(1, 1), [400, 100]);
});

test('dots grow with force and saturate at full scale', () => {
  assert.equal(dotRadius(0, 50, 3, 12), 3);
  assert.equal(dotRadius(50, 50, 3, 12), 12);
  assert.equal(dotRadius(500, 50, 3, 12), 12);
  assert.ok(dotRadius(10, 50, 3, 12) < dotRadius(20, 50, 3, 12));
  assert.equal(forceColour(0, 50), 'rgb(49,54,149)');
  assert.equal(forceColour(50, 50), 'rgb(253,231,37)');
});
