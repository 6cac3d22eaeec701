#pragma once
// What both frame parsers do with a good frame and with their output vector. Internal.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/wire/raw_frame.hpp"
#include "core/wire/seq_tracker.hpp"

namespace insoled::core::detail {

// Appends a good frame to `out`: sets lost_before from `seq` and counts it in `c`.
inline void deliver_frame(raw_frame f, seq_tracker& seq, frame_counters& c, std::vector<raw_frame>& out) {
  f.lost_before = seq.on_frame(f.seq, f.t_ms);
  c.lost_samples += f.lost_before;
  ++c.frames;
  out.push_back(f);
}

// Makes room for `more` frames in `out` before a feed, so that no frame reallocates; grows at
// least geometrically so that many small feeds into one vector stay linear.
inline void reserve_frames(std::vector<raw_frame>& out, std::size_t more) {
  const std::size_t need = out.size() + more;
  if (need > out.capacity()) out.reserve(std::max(need, 2 * out.capacity()));
}

}  // namespace insoled::core::detail
