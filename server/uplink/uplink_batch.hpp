#pragma once
// One POST /api/v1/ingest body from outbox rows (docs/hub.md, "The ingest protocol"), and the
// hub's answer read back. The records are encoded by server/records/activity_json.hpp, the JSON
// the API serves, so the hub reads exactly what the home stores. Pure.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "db/outbox.hpp"

namespace insoled::server::uplink {

using row_version = std::pair<std::int64_t, std::int64_t>;  // outbox id, version

struct built_batch {
  std::string body;
  std::vector<row_version> sent;      // the rows in the body, in order
  std::vector<row_version> vanished;  // rows whose record is gone: nothing to send, delete them
  bool full = false;                  // rows were left for the next batch (bytes or count)
};

// The rows of `entries` in order while the body stays within max_bytes (the first row always),
// with the episode in progress and the status when given (the status also when no row is).
built_batch build_batch(const std::vector<db::outbox_entry>& entries, const std::optional<core::episode>& in_progress,
                        const nlohmann::json* status, double sent_t_s, std::size_t max_bytes);

struct batch_answer {
  std::vector<row_version> stored;    // delete these
  std::vector<row_version> rejected;  // the hub will never store these: delete and count
  std::vector<std::string> reasons;   // of the rejected, in order
};

// Reads the hub's 200 body for the batch `sent`. Ids the hub names that were not sent are
// ignored. Throws std::runtime_error for a body that is not an answer.
batch_answer read_answer(const std::string& body, const std::vector<row_version>& sent);

}  // namespace insoled::server::uplink
