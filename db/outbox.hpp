#pragma once
// The uplink's outbox (schema version 6): the records the home has stored and the hub has not
// acknowledged. Rows are added by the triggers of migration 6 in the transaction that writes the
// record, while the uplink is on (set_uplink); the sender (server/uplink) reads a batch, posts it
// and deletes what the hub stored, each row only at the version it read, so a record written
// again meanwhile stays queued.
//
// Threading: as the connection (one thread). Errors: sqlite_error.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "core/daily/daily_summary.hpp"
#include "core/daily/episode.hpp"

namespace insoled::db {

class connection;

// Turns the triggers on or off (meta 'uplink'). Turning on when it was off queues every stored
// episode, gap and summary (the hub's upserts make a resend harmless); turning off empties the
// outbox (the next turn-on queues everything again). Returns the rows queued.
std::int64_t set_uplink(connection& db, bool on);

struct outbox_entry {
  std::int64_t id = 0;
  std::int64_t version = 0;
  // The record as stored now; monostate when it is gone (nothing to send: delete the row).
  std::variant<std::monostate, core::episode, core::gap, core::daily_summary> item;
};

// The oldest `limit` rows with their records.
std::vector<outbox_entry> read_outbox(connection& db, std::size_t limit);
// Deletes the rows (id, version) given, in one transaction; rows written again since (a newer
// version) stay. Returns the rows deleted.
std::int64_t remove_outbox(connection& db, const std::vector<std::pair<std::int64_t, std::int64_t>>& rows);
std::int64_t outbox_size(connection& db);
// The checkpoint of the episode in progress (cut_short false), if any: sent with every batch.
std::optional<core::episode> stored_in_progress(connection& db);

}  // namespace insoled::db
