#include "db/raw_minute_codec.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace insoled::db {

namespace {

constexpr std::size_t header_bytes = 41;
constexpr std::size_t correction_bytes = 8;
constexpr std::size_t width_bytes = core::sensor_count / 2;
constexpr unsigned max_width = 13;  // zigzag of -4095..4095

std::uint16_t zigzag(int v) { return static_cast<std::uint16_t>(v < 0 ? -2 * v - 1 : 2 * v); }
int unzigzag(std::uint32_t z) { return (z & 1) ? -static_cast<int>((z + 1) / 2) : static_cast<int>(z / 2); }

template <class T>
void put(std::vector<std::byte>& out, T v) {
  static_assert(std::endian::native == std::endian::little, "the layout is little-endian");
  const auto at = out.size();
  out.resize(at + sizeof v);
  std::memcpy(out.data() + at, &v, sizeof v);
}

// Reads little-endian values from a span, remembering whether it ran past the end.
class reader {
 public:
  explicit reader(std::span<const std::byte> d) : d_(d) {}
  template <class T>
  T get() {
    T v{};
    if (!take(sizeof v)) return v;
    std::memcpy(&v, d_.data() + at_ - sizeof v, sizeof v);
    return v;
  }
  // The next `n` bytes, or an empty span (and failed) when fewer are left.
  std::span<const std::byte> bytes(std::size_t n) {
    if (!take(n)) return {};
    return d_.subspan(at_ - n, n);
  }
  std::size_t left() const { return d_.size() - at_; }
  bool ok() const { return ok_; }

 private:
  bool take(std::size_t n) {
    if (!ok_ || n > left()) return ok_ = false;
    at_ += n;
    return true;
  }
  std::span<const std::byte> d_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

std::size_t packed_bytes(std::size_t m, unsigned w) { return (m * w + 7) / 8; }

}  // namespace

void raw_minute_encoder::push(double t_s, const core::adc_array& adc_in) {
  core::adc_array adc;
  for (std::size_t s = 0; s < adc.size(); ++s) adc[s] = std::min(adc_in[s], core::adc_max);
  if (n_ == 0) {
    t0_s_ = t_s;
    first_ = last_ = adc;
    decoded_us_ = 0;
    n_ = 1;
    return;
  }
  const std::int64_t actual_us = std::llround((t_s - t0_s_) * 1e6);
  const std::int64_t predicted_us = decoded_us_ + period_us_;
  if (std::llabs(actual_us - predicted_us) > max_time_error_us) {
    const std::int64_t c = actual_us - predicted_us;
    assert(c >= std::numeric_limits<std::int32_t>::min() && c <= std::numeric_limits<std::int32_t>::max());
    put(corrections_, n_);
    put(corrections_, static_cast<std::int32_t>(c));
    decoded_us_ = actual_us;
  } else {
    decoded_us_ = predicted_us;
  }
  for (std::size_t s = 0; s < adc.size(); ++s) pending_[s][pending_n_] = zigzag(adc[s] - last_[s]);
  last_ = adc;
  ++n_;
  if (++pending_n_ == raw_block_samples) pack_block();
}

void raw_minute_encoder::pack_block() {
  if (pending_n_ == 0) return;
  std::array<unsigned, core::sensor_count> w{};
  for (std::size_t s = 0; s < w.size(); ++s) {
    std::uint16_t any = 0;
    for (std::size_t i = 0; i < pending_n_; ++i) any |= pending_[s][i];
    w[s] = static_cast<unsigned>(std::bit_width(any));
  }
  for (std::size_t j = 0; j < width_bytes; ++j)
    blocks_.push_back(static_cast<std::byte>(w[2 * j] | (w[2 * j + 1] << 4)));
  for (std::size_t s = 0; s < w.size(); ++s) {
    std::uint64_t acc = 0;
    unsigned bits = 0;
    for (std::size_t i = 0; i < pending_n_; ++i) {
      acc |= std::uint64_t{pending_[s][i]} << bits;
      bits += w[s];
      for (; bits >= 8; bits -= 8, acc >>= 8) blocks_.push_back(static_cast<std::byte>(acc & 0xff));
    }
    if (bits > 0) blocks_.push_back(static_cast<std::byte>(acc & 0xff));
  }
  pending_n_ = 0;
}

std::vector<std::byte> raw_minute_encoder::finish() {
  std::vector<std::byte> out;
  if (n_ == 0) return out;
  pack_block();
  out.reserve(header_bytes + corrections_.size() + blocks_.size());
  put(out, raw_format);
  put(out, t0_s_);
  put(out, n_);
  put(out, period_us_);
  put(out, static_cast<std::uint32_t>(corrections_.size() / correction_bytes));
  for (const auto c : first_) put(out, c);
  out.insert(out.end(), corrections_.begin(), corrections_.end());
  out.insert(out.end(), blocks_.begin(), blocks_.end());
  *this = raw_minute_encoder(period_us_);
  return out;
}

std::optional<std::vector<raw_sample>> decode_raw_minute(std::span<const std::byte> data) {
  reader in(data);
  const auto format = in.get<std::uint8_t>();
  const auto t0_s = in.get<double>();
  const auto n = in.get<std::uint32_t>();
  const auto period_us = in.get<std::uint32_t>();
  const auto k = in.get<std::uint32_t>();
  if (!in.ok() || format != raw_format || n == 0 || !std::isfinite(t0_s)) return std::nullopt;
  // Every sample after the first takes at least the widths' share of its block: a bound on n
  // before anything is allocated.
  const std::size_t blocks = (n - 1 + raw_block_samples - 1) / raw_block_samples;
  if (k > in.left() / correction_bytes || blocks > in.left() / width_bytes) return std::nullopt;

  std::vector<raw_sample> out(n);
  for (auto& c : out[0].adc)
    if ((c = in.get<std::uint16_t>()) > core::adc_max) return std::nullopt;
  std::vector<std::int64_t> correction_us(n, 0);
  std::uint32_t last_index = 0;
  for (std::uint32_t j = 0; j < k; ++j) {
    const auto index = in.get<std::uint32_t>();
    const auto c = in.get<std::int32_t>();
    if (index <= last_index || index >= n) return std::nullopt;
    correction_us[index] = c;
    last_index = index;
  }
  std::int64_t offset_us = 0;
  out[0].t_s = t0_s;
  for (std::uint32_t i = 1; i < n; ++i) {
    offset_us += std::int64_t{period_us} + correction_us[i];
    out[i].t_s = t0_s + static_cast<double>(offset_us) * 1e-6;
  }

  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t first = 1 + b * raw_block_samples;
    const std::size_t m = std::min<std::size_t>(raw_block_samples, n - first);
    const auto widths = in.bytes(width_bytes);
    if (!in.ok()) return std::nullopt;
    for (std::size_t s = 0; s < core::sensor_count; ++s) {
      const unsigned w = (std::to_integer<unsigned>(widths[s / 2]) >> (s % 2 * 4)) & 0xf;
      if (w > max_width) return std::nullopt;
      const auto packed = in.bytes(packed_bytes(m, w));
      if (!in.ok()) return std::nullopt;
      std::uint64_t acc = 0;
      unsigned bits = 0;
      std::size_t next = 0;
      for (std::size_t i = 0; i < m; ++i) {
        for (; bits < w; bits += 8) acc |= std::uint64_t{std::to_integer<unsigned>(packed[next++])} << bits;
        const auto z = static_cast<std::uint32_t>(acc & ((std::uint64_t{1} << w) - 1));
        acc >>= w;
        bits -= w;
        const int v = out[first + i - 1].adc[s] + unzigzag(z);
        if (v < 0 || v > core::adc_max) return std::nullopt;
        out[first + i].adc[s] = static_cast<std::uint16_t>(v);
      }
    }
  }
  if (in.left() != 0) return std::nullopt;
  return out;
}

}  // namespace insoled::db
