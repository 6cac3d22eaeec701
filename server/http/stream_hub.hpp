#pragma once
// The live stream of one wearer, broadcast once and sent to many (STYLE habit 6): the status
// board's samples, averaged to the stream rate, episode events and a status message once a
// second, each serialized once and handed to every client's own strand. A new client first gets
// one `history` message: the last stream_history_s of samples and the recent episode events
// (built once per change of the history, however many clients join: 500 clients joining at once
// cost 500 sends of one shared text, not 500 x 250 messages ahead of their first live sample).
//
// Threading: the status board's listeners (attach) run on the link's strand and only average and
// post; everything else runs on the hub's own strand. Lifetime: made with make_shared; attach()
// before the link starts; stop() before the io_context stops.

#include <deque>
#include <memory>
#include <mutex>
#include <vector>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "config/daemon_config.hpp"
#include "server/http/sample_decimator.hpp"
#include "server/http/stream_messages.hpp"
#include "server/http/wearer_view.hpp"

namespace insoled::server::http {

// sample: dropped oldest first when a client is slow; the others never (history: the first
// message, one per client).
enum class message_kind { sample, episode, status, history };

// What the hub needs of a client. deliver() is called on the hub's strand and must only post.
class stream_client {
 public:
  virtual ~stream_client() = default;
  virtual void deliver(shared_text message, message_kind kind) = 0;
};

class stream_hub : public std::enable_shared_from_this<stream_hub> {
 public:
  // `wearer` must outlive the hub.
  stream_hub(boost::asio::any_io_executor executor, const wearer_view& wearer, const config::http_config& cfg,
             double sample_period_s);

  // Subscribes to the board's samples and episodes. REQUIRES: before the link starts.
  void attach(status_board& board);
  // Starts the status timer. Any thread.
  void start();
  // Stops the timer; no message is sent afterwards. Any thread.
  void stop();

  // Registers a client (held weakly) and sends it the history message first. Any thread.
  void join(const std::shared_ptr<stream_client>& client);
  // Unregisters a client (a slow one being closed): no message is delivered to it afterwards
  // and it no longer counts. Any thread.
  void leave(const std::weak_ptr<stream_client>& client);
  // Clients currently registered (any thread; for limits and tests).
  std::size_t clients() const;

  const wearer_view& wearer() const { return wearer_; }

 private:
  void broadcast(const shared_text& m, message_kind kind);
  void on_sample(const stream_sample& s);
  void on_episode(const episode_event& e);
  void do_status();

  boost::asio::strand<boost::asio::any_io_executor> strand_;
  const wearer_view& wearer_;
  double history_s_;
  sample_decimator decimator_;  // link's strand only
  boost::asio::steady_timer status_timer_;
  bool stopped_ = false;
  // Hub strand only:
  std::deque<std::pair<double, shared_text>> history_;  // (t_s, sample message)
  std::deque<shared_text> recent_episodes_;
  shared_text history_message_;  // of history_ and recent_episodes_; reset when they change
  std::vector<std::weak_ptr<stream_client>> clients_;
  mutable std::mutex count_mutex_;
  std::size_t count_ = 0;
};

}  // namespace insoled::server::http
