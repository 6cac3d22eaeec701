// The uplink's host name lookup within a deadline (server/uplink/host_lookup.hpp). The system
// resolver is used for what it answers from /etc/hosts and for numeric addresses; a resolver that
// does not answer cannot be made on 127.0.0.1 alone (it would need a name server of the test's
// own in place of resolv.conf's), so the deadline is tested with a lookup that blocks until the
// test lets it answer, in place of getaddrinfo.
#include "server/uplink/host_lookup.hpp"

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "server/uplink/hub_client.hpp"
#include "tests/support/loopback_port.hpp"

namespace insoled::test {
namespace {

using namespace std::chrono_literals;
using server::uplink::host_lookup;
using clock = std::chrono::steady_clock;

// A lookup that answers 127.0.0.1 when the test says so, counting its calls.
struct held_lookup {
  std::shared_ptr<std::promise<void>> release = std::make_shared<std::promise<void>>();
  std::shared_future<void> released = release->get_future().share();
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);

  host_lookup::lookup_fn fn() const {
    return [gate = released, calls = calls](const std::string&, const std::string& service) {
      ++*calls;
      gate.wait();
      return host_lookup::system_lookup("127.0.0.1", service);
    };
  }
};

TEST(host_lookup, a_numeric_address_is_taken_without_a_lookup) {
  held_lookup never;  // never released: a call would block past the deadline
  host_lookup l("127.0.0.1", "8090", never.fn());
  const auto found = l.resolve(clock::now() + 10s);
  ASSERT_TRUE(found);
  ASSERT_FALSE(found->empty());
  EXPECT_EQ(found->begin()->endpoint().address().to_string(), "127.0.0.1");
  EXPECT_EQ(found->begin()->endpoint().port(), 8090);
  EXPECT_EQ(*never.calls, 0);
}

TEST(host_lookup, localhost_through_the_system_resolver) {
  host_lookup l("localhost", "8090");  // /etc/hosts, no name server asked
  const auto found = l.resolve(clock::now() + 10s);
  ASSERT_TRUE(found);
  ASSERT_FALSE(found->empty());
  for (const auto& e : *found) EXPECT_TRUE(e.endpoint().address().is_loopback()) << e.endpoint();
}

TEST(host_lookup, a_lookup_past_the_deadline_is_left_and_waited_for_again_not_started_twice) {
  held_lookup held;
  host_lookup l("hub.example", "8090", held.fn());
  auto t0 = clock::now();
  EXPECT_FALSE(l.resolve(t0 + 200ms));
  auto took = clock::now() - t0;
  EXPECT_GE(took, 200ms);
  EXPECT_LT(took, 5s);  // the deadline's, not the lookup's (which has not answered at all)
  // The next try waits for the same lookup: no second thread for a resolver that hangs.
  t0 = clock::now();
  EXPECT_FALSE(l.resolve(t0 + 100ms));
  took = clock::now() - t0;
  EXPECT_GE(took, 100ms);
  EXPECT_LT(took, 5s);
  EXPECT_EQ(*held.calls, 1);
  // It answers: the next try takes that answer.
  held.release->set_value();
  const auto found = l.resolve(clock::now() + 10s);
  ASSERT_TRUE(found);
  EXPECT_EQ(found->begin()->endpoint().port(), 8090);
  EXPECT_EQ(*held.calls, 1);
  // Once answered, a later try looks the name up afresh.
  ASSERT_TRUE(l.resolve(clock::now() + 10s));
  EXPECT_EQ(*held.calls, 2);
}

TEST(host_lookup, the_resolvers_refusal_is_the_error) {
  host_lookup l("hub.example", "8090", [](const std::string&, const std::string&) -> host_lookup::endpoints {
    throw boost::system::system_error(boost::asio::error::host_not_found);
  });
  try {
    l.resolve(clock::now() + 10s);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot resolve hub.example: " + boost::system::error_code(boost::asio::error::host_not_found).message());
  }
}

// The hub's client looks its host up by name (localhost, from /etc/hosts) and goes on to the
// connect, which fails there: nothing listens on the port.
TEST(host_lookup, the_hub_client_connects_to_the_address_it_looked_up) {
  const auto port = free_loopback_port();
  server::uplink::hub_client client(*server::uplink::parse_hub_url("http://localhost:" + std::to_string(port)), "", 5);
  try {
    client.post_json("/api/v1/ingest", "token", "{}");
    FAIL() << "an answer from a port where nothing listens";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot connect to localhost:" + std::to_string(port) + ": ", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace insoled::test
