#pragma once
// The RECORDINGS... arguments of train, evaluate and apen: files, or folders whose *.csv files
// (not recursive, in name order) are taken.

#include <string>
#include <vector>

#include "core/recording/recording.hpp"

namespace insoled::server::cli {

// Throws std::runtime_error ("PATH: no such file or folder", "FOLDER: no .csv recordings") or
// core::recording_format_error (FILE:LINE:COL: ...). With `need_height`, a recording without
// `# height_m` is an error too ("FILE: no height_m ...").
std::vector<core::recording> read_recording_inputs(const std::vector<std::string>& args, bool need_height = true);

}  // namespace insoled::server::cli
