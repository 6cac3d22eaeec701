#include "core/wire/binary_frame_parser.hpp"

#include <algorithm>
#include <cstring>

#include "core/wire/frame_delivery.hpp"

namespace insoled::core {

namespace {

// Index of the first A5 at or after `from`, or n.
std::size_t find_sync_0(const std::uint8_t* data, std::size_t from, std::size_t n) {
  const void* hit = std::memchr(data + from, sync_0, n - from);
  return hit ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(hit) - data) : n;
}

}  // namespace

void binary_frame_parser::feed(std::span<const std::uint8_t> bytes, std::vector<raw_frame>& out) {
  detail::reserve_frames(out, (pending_size_ + bytes.size()) / binary_frame_size);
  if (pending_size_ > 0) {
    // Join the pending bytes with enough new ones to decide on all of them.
    const std::size_t take = std::min(bytes.size(), stage_.size() - pending_size_);
    std::copy_n(bytes.begin(), take, stage_.begin() + pending_size_);
    const std::size_t staged = pending_size_ + take;
    const std::size_t used = scan(std::span(stage_).first(staged), out);
    if (used < pending_size_) {
      // Still waiting on old bytes; then every new byte was staged (a full stage decides > 32).
      std::copy(stage_.begin() + used, stage_.begin() + staged, stage_.begin());
      pending_size_ = staged - used;
      return;
    }
    bytes = bytes.subspan(used - pending_size_);
    pending_size_ = 0;
  }
  const std::size_t used = scan(bytes, out);
  pending_size_ = bytes.size() - used;
  std::copy(bytes.begin() + used, bytes.end(), stage_.begin());
}

std::size_t binary_frame_parser::scan(std::span<const std::uint8_t> bytes, std::vector<raw_frame>& out) {
  const std::uint8_t* data = bytes.data();
  const std::size_t n = bytes.size();
  std::size_t p = 0;
  raw_frame f;
  while (p < n) {
    if (data[p] != sync_0) {
      const std::size_t q = find_sync_0(data, p, n);
      counters_.bytes_skipped += q - p;
      p = q;
      continue;
    }
    if (p + 1 == n) return p;  // a trailing A5 may start a sync pair
    if (data[p + 1] != sync_1) {
      ++counters_.bytes_skipped;
      ++p;
      continue;
    }
    if (n - p < binary_frame_size) return p;  // wait for the whole candidate
    const std::span<const std::uint8_t, binary_frame_size> candidate(data + p, binary_frame_size);
    switch (decode_binary_frame(candidate, f)) {
      case frame_check::good:
        detail::deliver_frame(f, seq_, counters_, out);
        p += binary_frame_size;
        continue;
      case frame_check::bad_version: ++counters_.bad_version; break;
      case frame_check::bad_crc: ++counters_.crc_errors; break;
      case frame_check::out_of_range: ++counters_.out_of_range; break;
    }
    ++counters_.bytes_skipped;  // resume the search one byte after the bad candidate's sync
    ++p;
  }
  return n;
}

void binary_frame_parser::finish(std::vector<raw_frame>&) {
  counters_.bytes_skipped += pending_size_;
  pending_size_ = 0;
}

void binary_frame_parser::reset() {
  counters_.bytes_skipped += pending_size_;
  pending_size_ = 0;
  seq_.reset();
}

}  // namespace insoled::core
