#pragma once
// The resolution at which insoled writes the values it derives (episodes, gaps, daily summaries):
// whatever stores, exports or serves them then shows what the instruments resolve, not binary
// artefacts of the arithmetic (5.130000114440918 s, a coverage of 9.999983549118042 h).
//
// Contract: values are rounded once, where they are made (core/daily), never by a writer, so that
// the SQLite store, the REST export, the CLI and the clinic hub hold the same numbers and compare
// equal field for field. Rounding is to the nearest, halves away from zero (std::round), and the
// result is the double nearest to the decimal, so the shortest decimal form prints it exactly.

#include <cmath>

namespace insoled::core {

// Times and durations: 1 ms, the resolution of the insole's clock (t_ms, PROTOCOL.md section 2).
inline constexpr int time_decimals = 3;
// Minutes (walking minutes per hour): the same 1 ms, to within a rounding of 6 ms.
inline constexpr int minutes_decimals = 4;
// Cadence in steps per minute.
inline constexpr int cadence_decimals = 2;
// Confidence and probabilities, 0..1.
inline constexpr int probability_decimals = 4;

// v rounded to `decimals` places (0..9). Non-finite values are returned as they are.
inline double round_to_decimals(double v, int decimals) {
  constexpr double scale[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
  const double k = scale[decimals < 0 ? 0 : decimals > 9 ? 9 : decimals];
  if (!std::isfinite(v)) return v;
  const double scaled = v * k;
  // Beyond 2^52 every double is an integer already: nothing to round, and no overflow.
  if (std::abs(scaled) >= 4503599627370496.0) return v;
  const double r = std::round(scaled) / k;
  return r == 0 ? 0.0 : r;  // never -0
}

inline double round_to_ms(double s) { return round_to_decimals(s, time_decimals); }

}  // namespace insoled::core
