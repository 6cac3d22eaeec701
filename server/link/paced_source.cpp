#include "server/link/paced_source.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>

#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>

namespace insoled::server {

paced_source::paced_source(boost::asio::any_io_executor executor, std::unique_ptr<chunk_feed> feed, double period_s)
    : executor_(executor),
      timer_(executor),
      feed_(std::move(feed)),
      period_(std::chrono::nanoseconds(static_cast<std::int64_t>(period_s * 1e9))) {
  assert(feed_ && period_.count() > 0);
}

void paced_source::async_open(open_handler h) {
  const auto ec = feed_->open();
  open_ = !ec;
  start_ = std::chrono::steady_clock::now();
  index_ = 0;
  chunk_.clear();
  chunk_read_ = 0;
  boost::asio::post(executor_, [h = std::move(h), ec] { h(ec); });
}

void paced_source::deliver(std::span<std::uint8_t> buffer, const read_handler& h) {
  const std::size_t n = std::min(buffer.size(), chunk_.size() - chunk_read_);
  std::memcpy(buffer.data(), chunk_.data() + chunk_read_, n);
  chunk_read_ += n;
  boost::asio::post(executor_, [h, n] { h({}, n); });
}

void paced_source::async_read_some(std::span<std::uint8_t> buffer, read_handler h) {
  if (!open_) {
    boost::asio::post(executor_, [h = std::move(h)] { h(boost::asio::error::operation_aborted, 0); });
    return;
  }
  if (chunk_read_ < chunk_.size()) return deliver(buffer, h);
  // The read completes when the next sample is due or, above 1000 samples a second (a fast
  // replay), when a millisecond's worth of them is: at most 1000 wake-ups a second.
  const std::int64_t batch =
      std::max<std::int64_t>(1, std::chrono::nanoseconds(std::chrono::milliseconds(1)) / period_);
  // Signed arithmetic: with an unsigned index, `now - due` would wrap for a due time ahead.
  const auto elapsed = period_ * (static_cast<std::int64_t>(index_) + batch - 1);
  auto due = start_ + elapsed;
  const auto now = std::chrono::steady_clock::now();
  if (now - due > std::chrono::seconds(1)) {
    start_ = now - elapsed;
    due = now;
  }
  timer_.expires_at(due);
  timer_.async_wait([this, buffer, h = std::move(h)](const boost::system::error_code& ec) {
    if (ec || !open_) return h(ec ? ec : boost::asio::error::operation_aborted, 0);
    chunk_.clear();
    chunk_read_ = 0;
    if (!feed_->next(chunk_)) return h(boost::asio::error::eof, 0);
    ++index_;
    // Every further sample already due goes out in the same read, as many as `buffer` holds: at
    // a high replay speed a wake-up finds many due, and one timer wait per sample (100,000 a
    // second at 1000 times real time) cost more than the samples' processing. The end of the
    // feed inside a batch is seen again by the next read.
    const auto woke = std::chrono::steady_clock::now();
    while (chunk_.size() < buffer.size() && start_ + period_ * static_cast<std::int64_t>(index_) <= woke &&
           feed_->next(chunk_))
      ++index_;
    deliver(buffer, h);
  });
}

void paced_source::close() {
  open_ = false;
  timer_.cancel();
}

std::string paced_source::description() const { return feed_->description(); }

}  // namespace insoled::server
