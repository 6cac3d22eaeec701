#include "server/http/stream_hub.hpp"

#include <boost/asio/post.hpp>

#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"

namespace insoled::server::http {

namespace {
constexpr std::size_t recent_episode_events = 20;
}

stream_hub::stream_hub(boost::asio::any_io_executor executor, const wearer_view& wearer, const config::http_config& cfg,
                       double sample_period_s)
    : strand_(boost::asio::make_strand(executor)),
      wearer_(wearer),
      history_s_(cfg.stream_history_s),
      decimator_(cfg.stream_rate_hz, sample_period_s),
      status_timer_(strand_) {}

void stream_hub::attach(status_board& board) {
  std::weak_ptr<stream_hub> weak = shared_from_this();
  board.add_listener([weak](const core::pipeline_sample& s) {
    auto self = weak.lock();
    if (!self) return;
    if (auto out = self->decimator_.push(s)) boost::asio::post(self->strand_, [self, v = *out] { self->on_sample(v); });
  });
  board.add_episode_listener([weak](const episode_event& e) {
    if (auto self = weak.lock()) boost::asio::post(self->strand_, [self, e] { self->on_episode(e); });
  });
}

void stream_hub::start() {
  boost::asio::post(strand_, [self = shared_from_this()] { self->do_status(); });
}

void stream_hub::stop() {
  boost::asio::post(strand_, [self = shared_from_this()] {
    self->stopped_ = true;
    self->status_timer_.cancel();
    self->clients_.clear();
  });
}

void stream_hub::do_status() {
  if (stopped_) return;
  if (!clients_.empty()) {
    const double now_s = host_now_s();
    broadcast(status_message(wearer_.status->snapshot(now_s), now_s, wearer_.lag_s), message_kind::status);
  }
  status_timer_.expires_after(std::chrono::seconds(1));
  status_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (!ec) self->do_status();
  });
}

void stream_hub::join(const std::shared_ptr<stream_client>& client) {
  boost::asio::post(strand_, [self = shared_from_this(), client] {
    if (self->stopped_) return;
    if (!self->history_message_) self->history_message_ = history_message(self->history_, self->recent_episodes_);
    client->deliver(self->history_message_, message_kind::history);
    self->clients_.push_back(client);
    std::lock_guard lock(self->count_mutex_);
    self->count_ = self->clients_.size();
  });
}

void stream_hub::leave(const std::weak_ptr<stream_client>& client) {
  boost::asio::post(strand_, [self = shared_from_this(), client] {
    auto& c = self->clients_;
    std::erase_if(c, [&](const std::weak_ptr<stream_client>& w) {
      return w.expired() || (!w.owner_before(client) && !client.owner_before(w));
    });
    std::lock_guard lock(self->count_mutex_);
    self->count_ = c.size();
  });
}

std::size_t stream_hub::clients() const {
  std::lock_guard lock(count_mutex_);
  return count_;
}

void stream_hub::broadcast(const shared_text& m, message_kind kind) {
  std::size_t live = 0;
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    if (auto c = clients_[i].lock()) {
      c->deliver(m, kind);
      if (live != i) clients_[live] = std::move(clients_[i]);  // (a self-move would empty it)
      ++live;
    }
  }
  clients_.resize(live);
  std::lock_guard lock(count_mutex_);
  count_ = live;
}

void stream_hub::on_sample(const stream_sample& s) {
  if (stopped_) return;
  auto m = sample_message(s);
  history_.emplace_back(s.t_s, m);
  while (!history_.empty() && history_.front().first < s.t_s - history_s_) history_.pop_front();
  history_message_.reset();
  broadcast(m, message_kind::sample);
}

void stream_hub::on_episode(const episode_event& e) {
  if (stopped_) return;
  auto m = episode_message(e, wearer_.id, wearer_.tz);
  recent_episodes_.push_back(m);
  while (recent_episodes_.size() > recent_episode_events) recent_episodes_.pop_front();
  history_message_.reset();
  broadcast(m, message_kind::episode);
}

}  // namespace insoled::server::http
