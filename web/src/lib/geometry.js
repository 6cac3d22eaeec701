// The insoles' geometry of PROTOCOL.md section 1, in metres: x to the wearer's right, y forward,
// origin midway between the heels at the back edge of the feet. H is the wearer's height (m).

export const SENSOR_NAMES = ['l_toe', 'l_met1', 'l_met5', 'l_mid', 'l_heel',
  'r_toe', 'r_met1', 'r_met5', 'r_mid', 'r_heel'];

export function footDimensions(height_m) {
  return { length_m: 0.152 * height_m, width_m: 0.055 * height_m, hip_m: 0.191 * height_m };
}

// The ten sensors {name, x_m, y_m, foot: 'l'|'r'} in the order of PROTOCOL.md section 1.
export function sensorPositions(height_m) {
  const { length_m: l, width_m: w, hip_m: L } = footDimensions(height_m);
  const lx = -L * 0.5, rx = L * 0.5;
  const rows = [
    [lx + 0.25 * w, 0.85], [lx + 0.25 * w, 0.73], [lx - 0.25 * w, 0.64], [lx - 0.25 * w, 0.50], [lx, 0.15],
    [rx - 0.25 * w, 0.85], [rx - 0.25 * w, 0.73], [rx + 0.25 * w, 0.64], [rx + 0.25 * w, 0.50], [rx, 0.15],
  ];
  return rows.map(([x, yf], i) => ({ name: SENSOR_NAMES[i], x_m: x, y_m: yf * l, foot: i < 5 ? 'l' : 'r' }));
}

// Outline of a right insole as (lateral offset in foot widths, forward position in foot lengths);
// the left one is its mirror image. Drawn only: no computation depends on it.
const RIGHT_OUTLINE = [
  [0, 0], [0.28, 0.03], [0.36, 0.14], [0.37, 0.35], [0.44, 0.55], [0.5, 0.68], [0.46, 0.8],
  [0.32, 0.92], [0.1, 0.99], [-0.12, 1.0], [-0.32, 0.96], [-0.46, 0.86], [-0.5, 0.74],
  [-0.44, 0.6], [-0.3, 0.45], [-0.31, 0.25], [-0.32, 0.12], [-0.27, 0.03],
];

// The outline polygon of one insole in metres.
export function insoleOutline(foot, height_m) {
  const { length_m: l, width_m: w, hip_m: L } = footDimensions(height_m);
  const cx = (foot === 'l' ? -0.5 : 0.5) * L;
  const mirror = foot === 'l' ? -1 : 1;
  return RIGHT_OUTLINE.map(([dx, yf]) => ({ x_m: cx + mirror * dx * w, y_m: yf * l }));
}

// The box that holds both insoles with a margin: {x0, x1, y0, y1} in metres.
export function drawingBounds(height_m) {
  const { length_m: l, width_m: w, hip_m: L } = footDimensions(height_m);
  return { x0: -0.5 * L - 0.7 * w, x1: 0.5 * L + 0.7 * w, y0: -0.06 * l, y1: 1.06 * l };
}

// Maps metres to canvas pixels at one scale for both axes (to scale), y pointing up.
// Returns {scale_px_per_m, toPx({x_m, y_m}) -> [px, py]}.
export function fitToCanvas(bounds, width_px, height_px) {
  const scale = Math.min(width_px / (bounds.x1 - bounds.x0), height_px / (bounds.y1 - bounds.y0));
  const ox = (width_px - scale * (bounds.x1 - bounds.x0)) / 2;
  const oy = (height_px - scale * (bounds.y1 - bounds.y0)) / 2;
  return {
    scale_px_per_m: scale,
    toPx: (x_m, y_m) => [ox + (x_m - bounds.x0) * scale, height_px - oy - (y_m - bounds.y0) * scale],
  };
}

// A sensor's dot: radius grows with the square root of force (area ~ force), 0..full_scale_n.
export function dotRadius(force_n, full_scale_n, min_px, max_px) {
  const f = Math.max(0, Math.min(1, (force_n || 0) / full_scale_n));
  return min_px + (max_px - min_px) * Math.sqrt(f);
}

// Colour of a force on a perceptual ramp (dark blue -> teal -> yellow), as "rgb(r,g,b)".
const RAMP = [[49, 54, 149], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
export function forceColour(force_n, full_scale_n) {
  const f = Math.max(0, Math.min(1, (force_n || 0) / full_scale_n)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(f));
  const u = f - i;
  const c = RAMP[i].map((a, k) => Math.round(a + (RAMP[i + 1][k] - a) * u));
  return `rgb(${c[0]},${c[1]},${c[2]})`;
}
