#include "server/link/link_supervisor.hpp"

#include <algorithm>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/error.hpp>

#include "core/base/steady_duration.hpp"
#include "core/base/text_buffer.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"

namespace insoled::server {

namespace {

using core::steady_duration;

std::string seconds_text(double s) { return core::rounded_decimal(s, 2) + " s"; }

}  // namespace

link_supervisor::link_supervisor(boost::asio::any_io_executor executor, std::unique_ptr<byte_source> source,
                                 const link_params& params, link_handlers handlers, status_board& status)
    : executor_(executor),
      source_(std::move(source)),
      params_(params),
      handlers_(std::move(handlers)),
      status_(status),
      watchdog_(executor),
      backoff_timer_(executor),
      backoff_s_(params.backoff_initial_s) {
  if (params.format == config::frame_format::text) parser_.emplace<core::text_frame_parser>();
}

void link_supervisor::start() {
  boost::asio::dispatch(executor_, [self = shared_from_this()] { self->do_open(); });
}

void link_supervisor::stop() {
  boost::asio::dispatch(executor_, [self = shared_from_this()] {
    if (self->phase_ == phase::stopped) return;
    const bool was_finished = self->phase_ == phase::finished;
    self->phase_ = phase::stopped;
    ++self->generation_;
    self->watchdog_.cancel();
    self->backoff_timer_.cancel();
    self->source_->close();
    if (was_finished) return;  // finish() released and reported already
    // Whatever is held back downstream belongs to the last stretch of data.
    if (self->stretch_ == stretch::streaming && self->handlers_.on_link_down) self->handlers_.on_link_down();
    self->status_.set_link(link_state::stopped);
  });
}

void link_supervisor::do_open() {
  if (phase_ == phase::stopped) return;
  const auto generation = ++generation_;
  phase_ = phase::connecting;
  opened_at_ = std::chrono::steady_clock::now();
  status_.set_link(link_state::connecting);
  log(log_level::debug, "link: opening ", source_->description());
  arm_watchdog(opened_at_ + steady_duration(params_.silence_timeout_s));
  source_->async_open(
      [self = shared_from_this(), generation](const boost::system::error_code& ec) { self->on_open(generation, ec); });
}

void link_supervisor::on_open(std::uint64_t generation, const boost::system::error_code& ec) {
  if (generation != generation_ || phase_ == phase::stopped) return;
  if (ec) {
    ++counters_.open_failures;
    if (const auto why = source_->finished()) return finish(*why);
    return link_down("cannot open " + source_->description() + ": " + ec.message());
  }
  ++counters_.connects;
  timeline_start_s_ = source_->timeline_start_s();
  timeline_clock_ = core::device_time();
  status_.set_replay(timeline_start_s_.has_value());
  publish_counters();
  log(log_level::info, "link: opened ", source_->description());
  do_read(generation);
}

void link_supervisor::do_read(std::uint64_t generation) {
  source_->async_read_some(buffer_,
                           [self = shared_from_this(), generation](const boost::system::error_code& ec, std::size_t n) {
                             self->on_read(generation, ec, n);
                           });
}

void link_supervisor::fail(const boost::system::error_code& ec, const char* what) {
  if (ec == boost::asio::error::operation_aborted) return;
  if (phase_ != phase::up) ++counters_.open_failures;
  if (ec == boost::asio::error::eof)
    if (const auto done = source_->finished()) return finish(*done);
  const std::string why = ec == boost::asio::error::eof ? "end of stream" : ec.message();
  link_down(std::string(what) + " " + source_->description() + ": " + why);
}

void link_supervisor::on_read(std::uint64_t generation, const boost::system::error_code& ec, std::size_t n) {
  if (generation != generation_ || phase_ == phase::stopped) return;
  if (ec) return fail(ec, "read");
  const double arrival_s = host_now_s();
  frames_.clear();
  const std::span<const std::uint8_t> bytes(buffer_.data(), n);
  std::visit([&](auto& p) { p.feed(bytes, frames_); }, parser_);
  for (const auto& f : frames_) on_frame(f, arrival_s);
  publish_counters();
  do_read(generation);
}

void link_supervisor::on_frame(const core::raw_frame& f, double arrival_s) {
  const double t_s = timeline_start_s_
                         ? *timeline_start_s_ + static_cast<double>(timeline_clock_.elapsed_ms(f.t_ms)) / 1000
                         : clock_.map(f.t_ms, arrival_s);
  bool link_gap = false;
  if (phase_ != phase::up) {
    phase_ = phase::up;
    backoff_s_ = params_.backoff_initial_s;
    status_.set_link(link_state::up);
    if (stretch_ == stretch::in_gap) {
      link_gap = true;
      ++counters_.gaps;
      counters_.gap_s += t_s - gap_start_s_;
      log(log_level::info, "link: up, data again after a gap of ", seconds_text(t_s - gap_start_s_));
      if (handlers_.on_gap) handlers_.on_gap(gap_start_s_, t_s);
    } else {
      log(log_level::info, "link: up");
    }
  }
  last_good_ = std::chrono::steady_clock::now();
  stretch_ = stretch::streaming;
  last_sample_t_s_ = t_s;
  if (handlers_.on_sample) handlers_.on_sample(f, t_s, link_gap);
}

void link_supervisor::arm_watchdog(time_point deadline) {
  watchdog_.expires_at(deadline);
  watchdog_.async_wait([self = shared_from_this(), generation = generation_](const boost::system::error_code& ec) {
    self->on_watchdog(generation, ec);
  });
}

void link_supervisor::on_watchdog(std::uint64_t generation, const boost::system::error_code& ec) {
  if (ec || generation != generation_ || phase_ == phase::stopped) return;
  const auto deadline = (phase_ == phase::up ? last_good_ : opened_at_) + steady_duration(params_.silence_timeout_s);
  if (std::chrono::steady_clock::now() < deadline) return arm_watchdog(deadline);
  ++counters_.silences;
  if (phase_ != phase::up) ++counters_.open_failures;
  link_down("no good frame from " + source_->description() + " for " + seconds_text(params_.silence_timeout_s));
}

void link_supervisor::link_down(const std::string& why) {
  const auto generation = ++generation_;
  watchdog_.cancel();
  source_->close();
  std::visit([](auto& p) { p.reset(); }, parser_);
  clock_.link_restarted();
  if (phase_ == phase::up) ++counters_.link_downs;
  if (stretch_ == stretch::streaming) {
    stretch_ = stretch::in_gap;
    gap_start_s_ = last_sample_t_s_;
    if (handlers_.on_link_down) handlers_.on_link_down();
  }
  phase_ = phase::backing_off;
  publish_counters();
  status_.set_link(link_state::down, why);
  log(log_level::warning, "link: down (", why, "); retrying in ", seconds_text(backoff_s_));
  backoff_timer_.expires_after(steady_duration(backoff_s_));
  backoff_s_ = std::min(backoff_s_ * 2, params_.backoff_max_s);
  backoff_timer_.async_wait([self = shared_from_this(), generation](const boost::system::error_code& ec) {
    if (ec || generation != self->generation_ || self->phase_ == phase::stopped) return;
    self->do_open();
  });
}

void link_supervisor::finish(const std::string& why) {
  ++generation_;
  phase_ = phase::finished;
  watchdog_.cancel();
  backoff_timer_.cancel();
  source_->close();
  if (stretch_ == stretch::streaming && handlers_.on_link_down) handlers_.on_link_down();
  if (handlers_.on_finished) handlers_.on_finished();
  publish_counters();
  status_.set_link(link_state::finished, why);
  log(log_level::info, "link: finished (", why, "); nothing more from ", source_->description(),
      ", the daemon keeps serving");
}

void link_supervisor::publish_counters() {
  counters_.frames = std::visit([](const auto& p) { return p.counters(); }, parser_);
  status_.set_counters(counters_);
}

}  // namespace insoled::server
