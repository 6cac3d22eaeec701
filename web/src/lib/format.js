// Numbers as the page shows them: always with their unit, rounded for reading, "–" for missing.
// Pure functions; English (en-GB) digits and separators everywhere.

export const MISSING = '–';

const nf = new Map();
function number(x, digits) {
  let f = nf.get(digits);
  if (!f) {
    f = new Intl.NumberFormat('en-GB', { minimumFractionDigits: digits, maximumFractionDigits: digits });
    nf.set(digits, f);
  }
  return f.format(x);
}

const ok = (x) => typeof x === 'number' && Number.isFinite(x);

// A number with a unit: fixed(12.345, 1, 'N') -> "12.3 N".
export function fixed(x, digits, unit) {
  if (!ok(x)) return MISSING;
  return unit ? `${number(x, digits)} ${unit}` : number(x, digits);
}

// A duration for reading: "45 s", "12 min", "1 h 05 min" (seconds shown below 2 minutes).
export function duration(s) {
  if (!ok(s) || s < 0) return MISSING;
  if (s < 120) return `${number(Math.round(s), 0)} s`;
  const min = Math.round(s / 60);
  if (min < 60) return `${min} min`;
  return `${Math.floor(min / 60)} h ${String(min % 60).padStart(2, '0')} min`;
}

export const minutes = (s, digits = 0) => fixed(ok(s) ? s / 60 : NaN, digits, 'min');
export const hours = (s, digits = 1) => fixed(ok(s) ? s / 3600 : NaN, digits, 'h');
export const newtons = (n, digits = 1) => fixed(n, digits, 'N');
export const seconds = (s, digits = 2) => fixed(s, digits, 's');
export const steps = (n) => fixed(n, 0, 'steps');
export const cadence = (spm) => fixed(spm, 0, 'steps/min');
export const count = (n, unit) => fixed(n, 0, unit);
// A 0..1 probability as a percentage: "87 %".
export const percent = (p) => fixed(ok(p) ? p * 100 : NaN, 0, '%');
// Metres shown in centimetres for the COP: "3.2 cm".
export const centimetres = (m) => fixed(ok(m) ? m * 100 : NaN, 1, 'cm');

// How long ago t_s was, at now_s: "4 s ago", "3 min ago", "2 h 10 min ago", "never".
export function ago(t_s, now_s) {
  if (!ok(t_s)) return 'never';
  const d = Math.max(0, now_s - t_s);
  return `${duration(d)} ago`;
}

const STATE_LABELS = { standing: 'Standing', walking: 'Walking', off_feet: 'Off feet', gap: 'No data' };

// The words for a PROTOCOL.md section 6 state name ("off_feet" -> "Off feet").
export function stateLabel(state) {
  return STATE_LABELS[state] ?? (state ? String(state) : 'Unknown');
}

const METHOD_LABELS = { ann: 'ANN', tam: 'TAM', cop_w: 'COP_W', cop_w_threshold: 'COP_W', cop_w_ceiling: 'COP_W ceiling' };
export function methodLabel(m) {
  return METHOD_LABELS[m] ?? (m ? String(m).toUpperCase() : MISSING);
}
