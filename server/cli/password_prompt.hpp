#pragma once
// A new password for `insoled user add` and `insoled user passwd`.

#include <string>

namespace insoled::server::cli {

// On a terminal: asks twice on stderr with echo off and requires the same answer. Otherwise: one
// line of stdin (its "\n" or "\r\n" dropped), for scripts. Throws std::runtime_error (one line)
// when stdin ends first or the two answers differ.
std::string read_new_password(const std::string& prompt);

}  // namespace insoled::server::cli
