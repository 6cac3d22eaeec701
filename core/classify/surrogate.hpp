#pragma once
// Phase-randomised Fourier surrogates (the paper's Appendix B; Schreiber and Schmitz 2000): the
// same amplitude spectrum with random phases, so the same linear correlations but no nonlinear
// structure. ApEn of a series against its surrogate tells determinism from linear noise.

#include <cstdint>
#include <span>
#include <vector>

namespace insoled::core {

// FFT, a uniform random phase per frequency (DC and, for even N, the Nyquist bin kept, the
// spectrum kept conjugate-symmetric), inverse FFT. Same length and mean as `x`; deterministic
// for a seed. An empty series gives an empty one.
std::vector<double> phase_randomised_surrogate(std::span<const double> x, std::uint64_t seed);

}  // namespace insoled::core
