#pragma once
// What the link supervisor reports about the insole link: its state and its counters.

#include <cstdint>
#include <string_view>

#include "core/wire/raw_frame.hpp"

namespace insoled::server {

enum class link_state {
  connecting,  // opening the source, or open and waiting for the first good frame
  up,          // good frames arriving
  down,        // failed or silent; waiting to retry (backoff)
  stopped,     // the daemon is stopping
  finished,    // a replay has no more data (its end, or a malformed file): the daemon keeps serving
};

std::string_view to_string(link_state s);

struct link_counters {
  core::frame_counters frames;      // totals over every connection (lost samples, CRC errors, ...)
  std::uint64_t connects = 0;       // sources opened
  std::uint64_t open_failures = 0;  // opens that failed, or opened links with no good frame at all
  std::uint64_t link_downs = 0;     // links that were up and went down: end of file, error, silence
  std::uint64_t silences = 0;       // times no good frame came for the silence timeout
  std::uint64_t gaps = 0;           // gaps recorded (a reconnect after samples had arrived)
  double gap_s = 0;                 // their total length, s
};

}  // namespace insoled::server
