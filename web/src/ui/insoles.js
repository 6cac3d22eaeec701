// Draws the two insoles to scale (PROTOCOL.md section 1) on a canvas: outlines, the ten sensors
// as dots coloured and sized by force, each foot's COP and the combined COP with their traces.
// draw() is the hot path of the live view: no allocation beyond the traces it is given.
import { sensorPositions, insoleOutline, drawingBounds, fitToCanvas, dotRadius, forceColour } from '../lib/geometry.js';

export const FULL_SCALE_N = 60;  // the force at which a dot is largest and yellow

export class insole_painter {
  constructor(canvas, height_m) {
    this.canvas = canvas;
    this.height_m = height_m;
    this.resize();
  }

  resize() {
    const c = this.canvas, dpr = window.devicePixelRatio || 1;
    const w = c.clientWidth || 360, h = c.clientHeight || 420;
    c.width = Math.round(w * dpr); c.height = Math.round(h * dpr);
    this.ctx = c.getContext('2d');
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.w = w; this.h = h;
    const fit = fitToCanvas(drawingBounds(this.height_m), w, h - 24);
    this.toPx = fit.toPx;
    this.scale = fit.scale_px_per_m;
    this.sensors = sensorPositions(this.height_m).map((s) => fit.toPx(s.x_m, s.y_m));
    this.outlines = ['l', 'r'].map((f) => insoleOutline(f, this.height_m).map((p) => fit.toPx(p.x_m, p.y_m)));
  }

  trace(points, colour) {
    const ctx = this.ctx;
    ctx.strokeStyle = colour;
    ctx.lineWidth = 2;
    ctx.beginPath();
    let pen = false;
    for (const [x, y] of points) {
      if (!Number.isFinite(x) || !Number.isFinite(y)) { pen = false; continue; }
      const [px, py] = this.toPx(x, y);
      if (pen) ctx.lineTo(px, py); else { ctx.moveTo(px, py); pen = true; }
    }
    ctx.stroke();
  }

  marker(p, colour, r) {
    if (!p || !Number.isFinite(p.x_m) || !Number.isFinite(p.y_m)) return;
    const ctx = this.ctx, [px, py] = this.toPx(p.x_m, p.y_m);
    ctx.fillStyle = colour; ctx.strokeStyle = '#000'; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.arc(px, py, r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
  }

  // sample: live_model's latest (or null); traces: live_model.traces().
  draw(sample, traces) {
    const ctx = this.ctx;
    ctx.clearRect(0, 0, this.w, this.h);
    ctx.fillStyle = '#f3f4f6'; ctx.strokeStyle = '#4b5563'; ctx.lineWidth = 2;
    for (const o of this.outlines) {
      ctx.beginPath();
      o.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.closePath(); ctx.fill(); ctx.stroke();
    }
    for (let i = 0; i < 10; i++) {
      const f = sample ? sample.forces_n[i] : 0;
      const [x, y] = this.sensors[i];
      ctx.fillStyle = forceColour(f, FULL_SCALE_N);
      ctx.beginPath(); ctx.arc(x, y, dotRadius(f, FULL_SCALE_N, 4, 0.018 * this.scale), 0, 2 * Math.PI); ctx.fill();
    }
    this.trace(traces.l, '#b45309'); this.trace(traces.r, '#b45309'); this.trace(traces.c, '#7c3aed');
    if (sample) {
      this.marker(sample.cop_l, '#f59e0b', 5); this.marker(sample.cop_r, '#f59e0b', 5); this.marker(sample.cop, '#a78bfa', 7);
    }
    // scale bar: 5 cm
    const bar = 0.05 * this.scale;
    ctx.strokeStyle = '#111'; ctx.fillStyle = '#111'; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.moveTo(8, this.h - 10); ctx.lineTo(8 + bar, this.h - 10); ctx.stroke();
    ctx.font = '12px system-ui, sans-serif'; ctx.fillText('5 cm', 12 + bar, this.h - 6);
  }
}
