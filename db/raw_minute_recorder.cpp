#include "db/raw_minute_recorder.hpp"

#include <cmath>

namespace insoled::db {

void raw_minute_recorder::push(double t_s, const core::adc_array& adc) {
  if (last_t_s_ && !(t_s > *last_t_s_)) {
    ++dropped_;
    return;
  }
  last_t_s_ = t_s;
  const auto minute_t_s = static_cast<std::int64_t>(std::floor(t_s / 60)) * 60;
  if (encoder_.samples() > 0 && (minute_t_s != minute_t_s_ || encoder_.samples() >= max_row_samples)) finish();
  if (encoder_.samples() == 0) minute_t_s_ = minute_t_s;
  encoder_.push(t_s, adc);
}

void raw_minute_recorder::finish() {
  if (encoder_.samples() == 0) return;
  raw_minute row;
  row.minute_t_s = minute_t_s_;
  row.first_t_s = encoder_.first_t_s();
  row.samples = static_cast<std::int32_t>(encoder_.samples());
  row.data = encoder_.finish();
  if (!writer_.submit(store_item{std::move(row)})) ++refused_;
}

}  // namespace insoled::db
