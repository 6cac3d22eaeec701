// The live stream WebSocket (/api/v1/wearers/{id}/stream, docs/api.md) with reconnection: after any close it
// tries again (reconnect.js delays) until stop(). Messages go to model.take().
import { reconnectDelay_ms } from '../lib/reconnect.js';

export class live_stream {
  // model: a live_model; onState(state, info): 'connecting' | 'open' | 'waiting' (info.retry_ms)
  // | 'closed'; called on every change.
  constructor(wearer_id, model, onState) {
    this.url = `${location.protocol === 'https:' ? 'wss' : 'ws'}://${location.host}/api/v1/wearers/${encodeURIComponent(wearer_id)}/stream`;
    this.model = model;
    this.onState = onState;
    this.attempt = 0;
    this.stopped = false;
    this.timer = null;
    this.ws = null;
    this.connects = 0;  // how many times a socket opened (1 + reconnections)
    this.connect();
  }

  connect() {
    if (this.stopped) return;
    this.onState('connecting', {});
    const ws = new WebSocket(this.url);
    this.ws = ws;
    ws.onopen = () => { this.attempt = 0; this.connects++; this.onState('open', { connects: this.connects }); };
    ws.onmessage = (ev) => {
      let m;
      try { m = JSON.parse(ev.data); } catch { this.model.dropped++; return; }
      this.model.take(m);
    };
    ws.onclose = (ev) => {
      if (this.ws !== ws || this.stopped) return;
      const retry_ms = reconnectDelay_ms(this.attempt++);
      this.onState('waiting', { retry_ms, code: ev.code, reason: ev.reason });
      this.timer = setTimeout(() => this.connect(), retry_ms);
    };
  }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
    if (this.ws) this.ws.close(1000, 'page left');
    this.onState('closed', {});
  }
}
