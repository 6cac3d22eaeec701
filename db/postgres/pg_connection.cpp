#include "db/postgres/pg_connection.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <libpq-fe.h>

#include "db/postgres/pg_error.hpp"

namespace insoled::db::pg {

namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

[[noreturn]] void throw_result_error(PGresult* r, PGconn* c) {
  const char* field = r ? PQresultErrorField(r, PG_DIAG_SQLSTATE) : nullptr;
  std::string state = field ? field : "";  // copied: the field lives in r
  std::string what = r ? PQresultErrorMessage(r) : "";
  if (what.empty() && c) what = PQerrorMessage(c);
  if (r) PQclear(r);
  throw pg_error("postgres: " + trim(what), state);
}

}  // namespace

param to_param(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return std::string(buf);
}
param to_param(std::int64_t v) { return std::to_string(v); }
param to_param(int v) { return std::to_string(v); }
param to_param(bool v) { return std::string(v ? "t" : "f"); }
param to_param(std::string_view v) { return std::string(v); }
param to_param(const std::string& v) { return v; }
param to_param(const char* v) { return std::string(v); }

std::string array_literal(const std::vector<double>& v) {
  std::string out = "{";
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    if (i) out += ',';
    out += buf;
  }
  return out + "}";
}

std::string array_literal(const std::vector<std::int64_t>& v) {
  std::string out = "{";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + std::to_string(v[i]);
  return out + "}";
}

std::string array_literal(const std::vector<bool>& v) {
  std::string out = "{";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? "," : "") + std::string(v[i] ? "t" : "f");
  return out + "}";
}

std::string array_literal(const std::vector<std::string>& v) {
  std::string out = "{";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ',';
    out += '"';
    for (char c : v[i]) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    out += '"';
  }
  return out + "}";
}

result::~result() {
  if (r_) PQclear(r_);
}

result& result::operator=(result&& o) noexcept {
  if (this != &o) {
    if (r_) PQclear(r_);
    r_ = o.r_;
    o.r_ = nullptr;
  }
  return *this;
}

int result::rows() const { return PQntuples(r_); }
bool result::is_null(int row, int col) const { return PQgetisnull(r_, row, col) != 0; }
std::string_view result::text(int row, int col) const {
  return {PQgetvalue(r_, row, col), static_cast<std::size_t>(PQgetlength(r_, row, col))};
}

double result::real(int row, int col) const {
  const char* s = PQgetvalue(r_, row, col);
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s) throw pg_error("postgres: not a number in column " + std::to_string(col) + ": " + s, "");
  return v;
}

std::int64_t result::integer(int row, int col) const {
  const auto t = text(row, col);
  std::int64_t v = 0;
  const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || p != t.data() + t.size())
    throw pg_error("postgres: not an integer in column " + std::to_string(col) + ": " + std::string(t), "");
  return v;
}

bool result::boolean(int row, int col) const { return text(row, col) == "t"; }

std::optional<double> result::real_or_null(int row, int col) const {
  if (is_null(row, col)) return std::nullopt;
  return real(row, col);
}

std::int64_t result::affected() const {
  const char* n = PQcmdTuples(r_);
  return n && *n ? std::strtoll(n, nullptr, 10) : 0;
}

connection::connection(const std::string& url) : c_(PQconnectdb(url.c_str())) {
  if (!c_) throw pg_error("postgres: out of memory", "");
  if (PQstatus(c_) != CONNECTION_OK) {
    std::string what = trim(PQerrorMessage(c_));
    PQfinish(c_);
    c_ = nullptr;
    throw pg_error("postgres: cannot connect: " + what, "08001");
  }
  PQsetNoticeProcessor(
      c_, [](void*, const char*) {}, nullptr);  // NOTICEs (IF NOT EXISTS) are noise
}

connection::~connection() {
  if (c_) PQfinish(c_);
}

bool connection::ok() const { return c_ && PQstatus(c_) == CONNECTION_OK; }

void connection::exec(const std::string& sql) {
  PGresult* r = PQexec(c_, sql.c_str());
  const auto s = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (s != PGRES_COMMAND_OK && s != PGRES_TUPLES_OK) throw_result_error(r, c_);
  PQclear(r);
}

result connection::query(const std::string& sql, const std::vector<param>& params) {
  std::vector<const char*> values(params.size());
  for (std::size_t i = 0; i < params.size(); ++i) values[i] = params[i] ? params[i]->c_str() : nullptr;
  PGresult* r =
      PQexecParams(c_, sql.c_str(), static_cast<int>(params.size()), nullptr, values.data(), nullptr, nullptr, 0);
  const auto s = r ? PQresultStatus(r) : PGRES_FATAL_ERROR;
  if (s != PGRES_COMMAND_OK && s != PGRES_TUPLES_OK) throw_result_error(r, c_);
  return result(r);
}

}  // namespace insoled::db::pg
