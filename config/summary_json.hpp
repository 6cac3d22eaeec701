#pragma once
// evaluation_summary <-> JSON, shared by the model file and the evaluate report. Internal.

#include <string>

#include <nlohmann/json.hpp>

#include "core/classify/evaluation.hpp"

namespace insoled::config::detail {

// The per-method object of report_json.hpp, without "filtered", with "samples" and "recordings".
nlohmann::json summary_json(const core::evaluation_summary& s);
// Throws field_error naming the field at fault.
core::evaluation_summary summary_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace insoled::config::detail
