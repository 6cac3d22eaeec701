#include "server/link/simulator_feed.hpp"

#include <memory>

#include "core/base/seeded_rng.hpp"
#include "core/sim/sim_day.hpp"
#include "core/sim/sim_link.hpp"
#include "core/sim/sim_measurement.hpp"
#include "core/sim/simulator.hpp"

namespace insoled::server {

namespace {

// The simulated day (core::make_day_source) measured by a clean insole and framed by
// core::simulated_link with the configured faults; open() starts the day again from its first
// sample. (Not core::simulated_insole: the wearer here takes the configured height, so that the
// daemon's sensor geometry is the simulated wearer's.)
class simulator_feed final : public chunk_feed {
 public:
  explicit simulator_feed(const config::daemon_config& c)
      : group_(c.wearer.group == "patient" ? core::sim_group::patient : core::sim_group::healthy),
        height_m_(c.wearer.height_m),
        seed_(c.source.seed),
        faults_(*core::parse_link_fault_spec(c.source.faults, nullptr)) {}  // checked by config

  boost::system::error_code open() override {
    link_.reset();
    sim_.reset();
    core::seeded_rng rng(seed_);
    auto w = core::make_wearer(group_, group_ == core::sim_group::patient ? "P01" : "H01", rng);
    w.height_m = height_m_;  // the daemon's geometry is the configured wearer's
    core::day_params day;
    day.begins_on_feet = true;  // the wearer gets up as the daemon starts: the dashboard moves at once
    auto plan = core::make_day_source(w, day);
    sim_ = std::make_unique<core::simulator>(w, std::move(plan), core::clean_insole(), seed_);
    link_ = std::make_unique<core::simulated_link>(*sim_, core::wire_format::binary, faults_, seed_ + 7);
    return {};
  }

  bool next(std::vector<std::uint8_t>& out) override {
    if (!link_ || link_->done()) return false;
    const auto& bytes = link_->next_bytes();
    out.insert(out.end(), bytes.begin(), bytes.end());
    return true;
  }

  std::string description() const override {
    return std::string("simulated day (") + (group_ == core::sim_group::patient ? "patient" : "healthy") + ", seed " +
           std::to_string(seed_) + ")";
  }

 private:
  core::sim_group group_;
  double height_m_;
  std::uint64_t seed_;
  core::link_fault_spec faults_;
  std::unique_ptr<core::simulator> sim_;
  std::unique_ptr<core::simulated_link> link_;
};

}  // namespace

std::unique_ptr<chunk_feed> make_simulator_feed(const config::daemon_config& c) {
  return std::make_unique<simulator_feed>(c);
}

}  // namespace insoled::server
