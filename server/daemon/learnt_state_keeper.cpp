#include "server/daemon/learnt_state_keeper.hpp"

#include <sstream>

#include "db/connection.hpp"
#include "db/learnt_state_store.hpp"
#include "db/schema.hpp"
#include "server/base/host_clock.hpp"
#include "server/base/log.hpp"

namespace insoled::server {

std::string identity_of(const config::daemon_config& c) {
  std::ostringstream out;
  out.precision(17);
  out << "wearer id=" << c.wearer.id << " name=" << c.wearer.name << " height_m=" << c.wearer.height_m
      << " group=" << c.wearer.group << "; insole ";
  const auto& s = c.source;
  switch (s.kind) {
    case config::source_kind::serial: out << "serial " << s.path; break;
    case config::source_kind::tcp: out << "tcp " << s.host << ":" << s.port; break;
    case config::source_kind::replay: out << "replay " << s.path; break;
    case config::source_kind::simulator: out << "simulator seed=" << s.seed; break;
  }
  return out.str();
}

learnt_state_keeper::learnt_state_keeper(const config::daemon_config& c, core::sample_pipeline& pipeline,
                                         status_board& status)
    : identity_(identity_of(c)), pipeline_(&pipeline) {
  try {
    db_ = std::make_unique<db::connection>(c.storage.database);
    db::migrate(*db_);
    if (const auto l = db::load_learnt_state(*db_, identity_)) {
      pipeline.restore(*l);
      const auto now = pipeline.learnt();
      status.set_sensor_faults(now.sensor_faults);
      std::string faults;
      for (std::size_t k = 0; k < core::sensor_count; ++k)
        if (now.sensor_faults.fault[k] != core::sensor_fault::none)
          faults += ", " + fault_change_line(k, {}, now.sensor_faults);
      log(log_level::info, "insoled: learnt state restored from ", c.storage.database, " (",
          now.off_feet.block_means_n.size(), " s on the feet", now.swing_zero_n ? ", swing zeros" : "", faults, ")");
    } else {
      log(log_level::info, "insoled: no learnt state for this wearer and insole in ", c.storage.database,
          "; learning afresh");
    }
  } catch (const std::exception& e) {
    db_.reset();
    log(log_level::warning, "insoled: cannot keep the learnt state in ", c.storage.database, " (", e.what(),
        "); it is learnt afresh at every start");
    return;
  }
  // The saves run on the link's strand: a lock held by another writer (a backup) must not stall
  // the live classification for the busy timeout; a save that meets one fails at once and the next
  // one, a minute later, tries again.
  db_->set_busy_timeout(0);
  seen_faults_ = pipeline.sensor_faults().fault;
  status.add_listener([this](const core::pipeline_sample& s) {
    // A fault declared or cleared is saved at once: it is rare, and what a restart must not miss.
    const bool faults_changed = s.sensor_faults.fault != seen_faults_;
    seen_faults_ = s.sensor_faults.fault;
    if (++since_save_ >= save_interval_samples || faults_changed) save();
  });
}

learnt_state_keeper::~learnt_state_keeper() = default;

void learnt_state_keeper::save() {
  since_save_ = 0;
  if (!db_) return;
  try {
    db::save_learnt_state(*db_, identity_, pipeline_->learnt(), host_now_s());
    if (!last_error_.empty()) log(log_level::info, "insoled: the learnt state is saved again");
    last_error_.clear();
  } catch (const std::exception& e) {
    // Said once, and again only when the reason changes (a full disk or a read-only file system
    // fails every save, once a minute).
    if (last_error_ != e.what())
      log(log_level::warning, "insoled: cannot save the learnt state (", e.what(),
          "); trying again a minute of samples later, said again only when the reason changes");
    last_error_ = e.what();
  }
}

}  // namespace insoled::server
