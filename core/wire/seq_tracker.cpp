#include "core/wire/seq_tracker.hpp"

namespace insoled::core {

namespace {

constexpr std::uint32_t seq_cycle = 65536;
constexpr std::uint32_t clock_backwards = 0x80000000u;  // a step of 2^31 ms or more reads as back

}  // namespace

std::uint32_t seq_tracker::on_frame(std::uint16_t seq, std::uint32_t t_ms) {
  const bool first = !has_last_;
  const std::uint32_t elapsed_ms = t_ms - last_t_ms_;  // modular: a t_ms wrap is a small step
  const auto gap = static_cast<std::uint16_t>(seq - last_seq_ - 1u);
  const bool duplicate = seq == last_seq_;
  has_last_ = true;
  last_seq_ = seq;
  last_t_ms_ = t_ms;
  if (first || elapsed_ms >= clock_backwards || duplicate) return 0;

  std::uint32_t lost = gap;
  const std::uint32_t by_clock = elapsed_ms / nominal_period_ms;  // samples the clock says passed
  const std::uint32_t by_seq = lost + 1;
  if (by_clock > by_seq) lost += (by_clock - by_seq + seq_cycle / 2) / seq_cycle * seq_cycle;
  return lost;
}

}  // namespace insoled::core
