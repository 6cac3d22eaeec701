#include "config/json_fields.hpp"

#include <cmath>
#include <cstdio>

namespace insoled::config::detail {

namespace {

std::string kind(const nlohmann::json& j) { return j.type_name(); }

[[noreturn]] void wrong(const std::string& where, const std::string& expected, const nlohmann::json& j) {
  throw field_error(where + ": expected " + expected + ", got " + kind(j));
}

}  // namespace

std::string path_of(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

const nlohmann::json& field(const nlohmann::json& j, const std::string& where, const std::string& key) {
  if (!j.is_object()) wrong(where.empty() ? "top level" : where, "an object", j);
  const auto it = j.find(key);
  if (it == j.end()) throw field_error(path_of(where, key) + ": missing");
  return *it;
}

double number(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) wrong(where, "a number", j);
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw field_error(where + ": expected a finite number");
  return v;
}

double number_or_nan(const nlohmann::json& j, const std::string& where) {
  return j.is_null() ? std::nan("") : number(j, where);
}

std::uint64_t count(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
    wrong(where, "a whole number >= 0", j);
  return j.get<std::uint64_t>();
}

namespace {

std::string plain(double v) {
  char buf[32];
  if (v == std::floor(v) && std::abs(v) < 1e15)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

double number_in(const nlohmann::json& j, const std::string& where, double lo, double hi) {
  const double v = number(j, where);
  if (!(v >= lo && v <= hi))
    throw field_error(where + ": expected a number between " + plain(lo) + " and " + plain(hi) + ", got " + j.dump());
  return v;
}

std::uint64_t count_in(const nlohmann::json& j, const std::string& where, std::uint64_t lo, std::uint64_t hi) {
  if (j.is_number_float() || (j.is_number_integer() && !j.is_number_unsigned() && j.get<std::int64_t>() < 0) ||
      (j.is_number() && (j.get<double>() < static_cast<double>(lo) || j.get<double>() > static_cast<double>(hi))))
    throw field_error(where + ": expected a whole number between " + std::to_string(lo) + " and " + std::to_string(hi) +
                      ", got " + j.dump());
  const auto v = count(j, where);
  if (v < lo || v > hi)
    throw field_error(where + ": expected a whole number between " + std::to_string(lo) + " and " + std::to_string(hi) +
                      ", got " + j.dump());
  return v;
}

std::string text(const nlohmann::json& j, const std::string& where) {
  if (!j.is_string()) wrong(where, "a string", j);
  return j.get<std::string>();
}

bool flag(const nlohmann::json& j, const std::string& where) {
  if (!j.is_boolean()) wrong(where, "true or false", j);
  return j.get<bool>();
}

std::vector<double> numbers(const nlohmann::json& j, const std::string& where, std::size_t n) {
  if (!j.is_array())
    wrong(where, n == std::string::npos ? "an array of numbers" : "an array of " + std::to_string(n) + " numbers", j);
  if (n != std::string::npos && j.size() != n)
    throw field_error(where + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(j.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> texts(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array()) wrong(where, "an array of strings", j);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(text(j[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

nlohmann::json number_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace insoled::config::detail
