#pragma once
// The record of daily living as JSON: the server's message layer, shared by `insoled summarize`
// and the REST export. Field names are those of core/daily/episode.hpp and core/daily/daily_summary.hpp.

#include <cstdint>

#include <nlohmann/json.hpp>

#include "core/daily/activity_record.hpp"

namespace insoled::server::records {

class json_writer;

// "standing", "walking" or "off_feet" (PROTOCOL.md section 6).
const char* state_name(core::state s);

// An episode's data quality: "ok", or "sensor_fault" when a sensor had a fault declared during it
// (faulty_sensors != 0).
const char* data_quality_name(std::uint16_t faulty_sensors);
// The names (core/insole/sensor_layout.hpp) of the sensors set in the mask, in sensor order.
nlohmann::json faulty_sensors_json(std::uint16_t faulty_sensors);
nlohmann::json episode_json(const core::episode& e);
nlohmann::json gap_json(const core::gap& g);
// A day's object, keys sorted (as nlohmann-json writes them); with `partial` when given. The
// one description of a day's fields: day_json is its text read back.
void write_day(json_writer& out, const core::daily_summary& d, const bool* partial = nullptr);
nlohmann::json day_json(const core::daily_summary& d);
// {"episodes": [...], "gaps": [...], "days": [...]}
nlohmann::json activity_json(const core::activity_record& r);

}  // namespace insoled::server::records
