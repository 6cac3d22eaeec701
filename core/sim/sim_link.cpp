#include "core/sim/sim_link.hpp"

#include "core/wire/frame_encoder.hpp"

namespace insoled::core {

simulated_link::simulated_link(simulator& sim, wire_format format, const link_fault_spec& faults, std::uint64_t seed)
    : sim_(&sim), format_(format), faults_(faults, seed) {
  frame_.flags = flag_left_link_up;
}

const std::string& simulated_link::next_bytes() {
  last_ = &sim_->next();
  bytes_.clear();
  frame_.seq = static_cast<std::uint16_t>(last_->index & 0xffff);
  frame_.t_ms = faults_.device_t_ms(last_->t_s);
  frame_.adc = last_->adc;
  if (!faults_.delivered(last_->t_s)) return bytes_;
  bytes_ = faults_.burst();
  std::string one;
  if (format_ == wire_format::binary) {
    const auto b = encode_binary_frame(frame_);
    one.assign(reinterpret_cast<const char*>(b.data()), b.size());
  } else {
    one = encode_text_line(frame_);
  }
  faults_.garble(one);
  bytes_ += one;
  return bytes_;
}

}  // namespace insoled::core
