#pragma once
// The human-readable accuracy table of train and evaluate (METHOD.md section 4).

#include <ostream>
#include <vector>

#include "config/report_json.hpp"

namespace insoled::server::cli {

// One row per method: filter, standing / walking / mean / off-feet accuracy in %, delays at start
// and stop (mean +- SD ms), missed transitions; then the sample and recording counts.
void print_report_table(std::ostream& out, const std::vector<config::method_result>& rows);

}  // namespace insoled::server::cli
