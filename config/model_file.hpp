#pragma once
// The versioned JSON model file: everything of core::model (thresholds, weights, factor and
// off-feet parameters, post-filters, provenance with its reports). The format is written down in
// docs/classifiers.md; `"format": "insoled-model"` and `"version": 1` open every file.

#include <stdexcept>
#include <string>

#include "core/classify/model.hpp"

namespace insoled::config {

// Every problem with a model file: the message is one line, "PATH: what is wrong" (which field,
// what was expected, what was found).
class model_file_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws model_file_error when the file cannot be read, is not JSON, is not a model file, has
// another version, or a field is missing or of the wrong type or shape.
core::model load_model(const std::string& path);

// Parses model JSON text; `name` stands for the file in messages.
core::model parse_model(const std::string& text, const std::string& name);

// The JSON text of `m` (pretty-printed, doubles round-trip exactly).
std::string model_to_json(const core::model& m);

// Writes the file (through a temporary beside it, renamed into place). Throws model_file_error
// when it cannot be written.
void save_model(const core::model& m, const std::string& path);
// Whether save_model could write `path` now: creates and removes its temporary. Throws
// model_file_error naming the reason (a missing folder, no permission) when it could not. For a
// command that works for minutes before it saves.
void check_model_writable(const std::string& path);

}  // namespace insoled::config
