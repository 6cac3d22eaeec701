// When to try a dropped connection again: 0.5 s, 1 s, 2 s, ... up to 10 s, with up to 20 % jitter
// so that many pages do not come back in step. attempt counts from 0; rand in [0, 1).
export function reconnectDelay_ms(attempt, rand = Math.random()) {
  const base = Math.min(10000, 500 * 2 ** Math.max(0, attempt));
  return Math.round(base * (1 + 0.2 * rand));
}
