#pragma once
// Typed access to JSON fields with one-line errors that name the field by its path
// ("ann.w1[3]: expected 10 numbers, got 9"). Internal to config/.

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace insoled::config::detail {

// A problem at a field; the caller adds the file name.
class field_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `j[key]` of an object; `where` is j's own path ("" at the top).
const nlohmann::json& field(const nlohmann::json& j, const std::string& where, const std::string& key);
std::string path_of(const std::string& where, const std::string& key);

double number(const nlohmann::json& j, const std::string& where);         // finite number
double number_or_nan(const nlohmann::json& j, const std::string& where);  // number or null
std::uint64_t count(const nlohmann::json& j, const std::string& where);   // integer >= 0
// A finite number in [lo, hi], or a whole number in [lo, hi]: "where: expected ... between lo and hi, got x".
double number_in(const nlohmann::json& j, const std::string& where, double lo, double hi);
std::uint64_t count_in(const nlohmann::json& j, const std::string& where, std::uint64_t lo, std::uint64_t hi);
std::string text(const nlohmann::json& j, const std::string& where);
bool flag(const nlohmann::json& j, const std::string& where);
// An array of exactly `n` numbers (any length when n == npos).
std::vector<double> numbers(const nlohmann::json& j, const std::string& where, std::size_t n);
std::vector<std::string> texts(const nlohmann::json& j, const std::string& where);

// NaN as null, anything else as the number.
nlohmann::json number_json(double v);

}  // namespace insoled::config::detail
