#pragma once
// A byte_source that follows a script, for testing the link supervisor without a terminal or a
// socket (STYLE.md habit 4; leveldb's log_test StringSource). Each open takes the next `open`
// step; each read takes the next `bytes`, `error` or `silence` step. Handlers are posted to the
// executor, never run inside the call (the byte_source contract). Once the script is used up,
// opens fail with `not_found` and reads stay silent. Every call runs on the strand; counters
// may be read from the test thread once the link is stopped, or through `opens()` at any time.

#include <atomic>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <utility>
#include <variant>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/error.hpp>
#include <boost/asio/post.hpp>

#include "server/link/byte_source.hpp"

namespace insoled::test {

struct script_open {
  boost::system::error_code result;  // empty: the open succeeds
};
struct script_bytes {
  std::string bytes;  // handed out in reads of at most the reader's buffer size
};
struct script_error {
  boost::system::error_code ec;  // boost::asio::error::eof for the end of the stream
};
struct script_silence {};  // the read never completes until close()
// The read completes only after the next open, with `bytes`: a handler of a closed connection
// that fires late, which the supervisor must ignore (its generation is stale).
struct script_late_bytes {
  std::string bytes;
};
using script_step = std::variant<script_open, script_bytes, script_error, script_silence, script_late_bytes>;

class scripted_source final : public server::byte_source {
 public:
  scripted_source(boost::asio::any_io_executor ex, std::deque<script_step> script,
                  std::shared_ptr<std::atomic<int>> opens)
      : ex_(std::move(ex)), script_(std::move(script)), opens_(std::move(opens)) {}

  void async_open(open_handler h) override {
    ++*opens_;
    boost::system::error_code ec = boost::asio::error::not_found;
    if (!script_.empty() && std::holds_alternative<script_open>(script_.front())) {
      ec = std::get<script_open>(script_.front()).result;
      script_.pop_front();
    }
    if (late_) {  // the stale read of the connection before fires now, after the reopen
      boost::asio::post(ex_, [h = std::move(late_), n = late_n_] { h({}, n); });
      late_ = nullptr;
    }
    boost::asio::post(ex_, [h = std::move(h), ec] { h(ec); });
  }

  void async_read_some(std::span<std::uint8_t> buffer, read_handler h) override {
    if (script_.empty() || std::holds_alternative<script_open>(script_.front())) {
      pending_ = std::move(h);  // silent until closed
      return;
    }
    auto& step = script_.front();
    if (auto* b = std::get_if<script_bytes>(&step)) {
      const std::size_t n = std::min(buffer.size(), b->bytes.size());
      std::copy_n(b->bytes.begin(), n, buffer.begin());
      b->bytes.erase(0, n);
      if (b->bytes.empty()) script_.pop_front();
      boost::asio::post(ex_, [h = std::move(h), n] { h({}, n); });
    } else if (auto* e = std::get_if<script_error>(&step)) {
      const auto ec = e->ec;
      script_.pop_front();
      boost::asio::post(ex_, [h = std::move(h), ec] { h(ec, 0); });
    } else if (std::holds_alternative<script_silence>(step)) {
      script_.pop_front();
      pending_ = std::move(h);
    } else if (auto* l = std::get_if<script_late_bytes>(&step)) {
      late_n_ = std::min(buffer.size(), l->bytes.size());
      std::copy_n(l->bytes.begin(), late_n_, buffer.begin());
      script_.pop_front();
      late_ = std::move(h);  // not aborted by close(): it fires after the next open
    }
  }

  void close() override {
    if (pending_) boost::asio::post(ex_, [h = std::move(pending_)] { h(boost::asio::error::operation_aborted, 0); });
    pending_ = nullptr;
  }

  std::string description() const override { return "scripted"; }

 private:
  boost::asio::any_io_executor ex_;
  std::deque<script_step> script_;
  std::shared_ptr<std::atomic<int>> opens_;
  read_handler pending_;
  read_handler late_;
  std::size_t late_n_ = 0;
};

}  // namespace insoled::test
