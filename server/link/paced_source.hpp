#pragma once
// A byte_source that hands out a chunk_feed's samples on a fixed schedule: sample k becomes
// readable at open time + k * period_s (absolute, so the rate does not drift); a read returns
// every sample due by then that fits its buffer. If it falls more
// than a second behind (the host was suspended) it starts the schedule again from now instead of
// bursting. At the end of the feed, reads fail with boost::asio::error::eof (and finished() says
// whether that end is for good).

#include <cstdint>
#include <memory>
#include <vector>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>

#include "server/link/byte_source.hpp"
#include "server/link/chunk_feed.hpp"

namespace insoled::server {

class paced_source final : public byte_source {
 public:
  // `executor`: the link's strand. REQUIRES: feed not null, period_s > 0.
  paced_source(boost::asio::any_io_executor executor, std::unique_ptr<chunk_feed> feed, double period_s);

  void async_open(open_handler h) override;
  void async_read_some(std::span<std::uint8_t> buffer, read_handler h) override;
  void close() override;
  std::string description() const override;
  std::optional<double> timeline_start_s() const override { return feed_->timeline_start_s(); }
  std::optional<std::string> finished() const override { return feed_->finished(); }

 private:
  // Copies pending bytes into `buffer` and completes `h` (posted, never inline).
  void deliver(std::span<std::uint8_t> buffer, const read_handler& h);

  boost::asio::any_io_executor executor_;
  boost::asio::steady_timer timer_;
  std::unique_ptr<chunk_feed> feed_;
  std::chrono::nanoseconds period_;
  std::chrono::steady_clock::time_point start_;
  std::uint64_t index_ = 0;          // samples taken from the feed since open
  std::vector<std::uint8_t> chunk_;  // bytes of the current sample not yet read
  std::size_t chunk_read_ = 0;
  bool open_ = false;
};

}  // namespace insoled::server
