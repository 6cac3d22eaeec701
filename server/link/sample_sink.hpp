#pragma once
// Where classified samples go after the status board: the episode builder and its store (issue
// 6) implement this. Calls come on the link's strand, in order.

#include "core/classify/sample_pipeline.hpp"
#include "core/wire/raw_frame.hpp"

namespace insoled::server {

class sample_sink {
 public:
  virtual ~sample_sink() = default;
  // Every good frame as it arrives, with its host time, before it is classified (the raw record).
  // Must not block: hand heavy work (SQLite) to another thread. The same for the calls below.
  virtual void on_frame(const core::raw_frame& frame, double t_s) = 0;
  // Every classified sample, in order. With a post-filter bridge (core/classify/run_bridge.hpp) a sample
  // comes the bridge's lag after its own frame, and those held back come when the link
  // goes down.
  virtual void on_sample(const core::pipeline_sample& s) = 0;
  // A link gap from the last sample before it to the first after it (host seconds).
  virtual void on_gap(double start_s, double end_s) = 0;
  // The source has finished (a replay at its end): close the episode in progress and store it;
  // the daemon goes on serving. After on_link_down's samples.
  virtual void on_stream_end() = 0;
  // The daemon is stopping: store everything pending. May block, bounded; called once, after the
  // link has stopped. False when something was lost (the daemon then exits non-zero).
  virtual bool flush() = 0;
};

}  // namespace insoled::server
