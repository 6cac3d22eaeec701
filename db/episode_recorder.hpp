#pragma once
// The daemon's end of storage: the episode builder on the real-time thread, feeding the storage
// thread, with a checkpoint of the open episode every checkpoint_interval_s of sample time. A
// kill -9 then loses at most that interval plus the writer's batch delay.

#include <optional>
#include <string>

#include "core/classify/classified_sample.hpp"
#include "core/daily/episode_builder.hpp"
#include "db/episode_writer.hpp"

namespace insoled::db {

class episode_recorder {
 public:
  // Lifetime: `writer` must outlive the recorder. REQUIRES: 0 < checkpoint_interval_s <= 5.
  episode_recorder(episode_writer& writer, core::episode_rules rules, std::string classifier,
                   double checkpoint_interval_s = 1.0)
      : writer_(writer), builder_(rules, std::move(classifier)), interval_s_(checkpoint_interval_s) {}

  // One sample; never blocks on SQLite. Called on the real-time thread only.
  void push(const core::classified_sample& s) {
    writer_.submit(builder_.push(s));
    if (!last_checkpoint_t_s_ || s.t_s - *last_checkpoint_t_s_ >= interval_s_) {
      if (const auto open = builder_.in_progress()) writer_.checkpoint(*open);
      last_checkpoint_t_s_ = s.t_s;
    }
  }
  // At a clean stop: closes the open episode (cut short) and hands it to the writer.
  void finish() {
    writer_.submit(builder_.finish());
    last_checkpoint_t_s_.reset();
  }
  // For live status.
  std::optional<core::episode> in_progress() const { return builder_.in_progress(); }
  const core::episode_builder& builder() const { return builder_; }

 private:
  episode_writer& writer_;
  core::episode_builder builder_;
  double interval_s_;
  std::optional<double> last_checkpoint_t_s_;
};

}  // namespace insoled::db
