#include "server/cli/recording_stream.hpp"

#include <stdexcept>

#include "core/signal/factors.hpp"

namespace insoled::server::cli {

recording_stream::recording_stream(const std::string& path, const std::string& what_needs_height)
    : file_(path, std::ios::binary), reader_(file_, path) {
  if (!file_) throw std::runtime_error(path + ": cannot open");
  if (!reader_.read_header()) throw std::runtime_error(reader_.error()->what());
  if (!reader_.header().height_m)
    throw std::runtime_error(path + ": no height_m in the header; " + what_needs_height + " the sensor geometry");
}

bool recording_stream::next(core::recorded_sample& s, bool& gap_before) {
  if (!reader_.next(s)) {
    if (reader_.error()) throw std::runtime_error(reader_.error()->what());
    return false;
  }
  gap_before = previous_t_s_ && core::is_sample_gap(*previous_t_s_, s.t_s, reader_.header().fs_hz);
  previous_t_s_ = s.t_s;
  return true;
}

}  // namespace insoled::server::cli
