#pragma once
// One sample row of a recording (PROTOCOL.md section 5): text in, sample or problem out; no I/O.

#include <optional>
#include <string_view>

#include "core/recording/recording.hpp"
#include "core/recording/recording_error.hpp"

namespace insoled::core {

// Parses "t_s,<ten forces>[,state]" into `out`. t_s must be a finite number >= 0 (that it grows
// from row to row is the reader's check), each force a finite number >= 0 in newtons, the state
// empty (no reference), 0, 1 or 2. Numbers are read with std::from_chars: no locale, no spaces, no '+'.
// Without a state column, out.reference is empty. REQUIRES: `line` has no line end.
// On a problem `out` is partly written and the problem names the first bad field from the left.
std::optional<line_problem> parse_sample_row(std::string_view line, bool has_state, recorded_sample& out);

}  // namespace insoled::core
