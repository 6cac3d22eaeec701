#pragma once
// RAII libpq: one connection, parameterised queries only (values never enter the SQL text),
// results in text format.
//
// Threading: a connection is used by one thread at a time (pg_pool hands each to one caller).
// Errors: pg_error with the SQLSTATE. Lifetime: results own their PGresult and may outlive the
// query call, not the process.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

struct pg_conn;
struct pg_result;

namespace insoled::db::pg {

// One parameter in text form, or NULL.
using param = std::optional<std::string>;

param to_param(double v);  // %.17g: the same double comes back
param to_param(std::int64_t v);
param to_param(int v);
param to_param(bool v);
param to_param(std::string_view v);
param to_param(const std::string& v);
param to_param(const char* v);
template <class T>
param to_param(const std::optional<T>& v) {
  return v ? to_param(*v) : param{};
}

// A PostgreSQL array literal ("{1.5,2}", "{\"a\",\"b\"}") for $n::float8[] or $n::text[].
std::string array_literal(const std::vector<double>& v);
std::string array_literal(const std::vector<std::int64_t>& v);
std::string array_literal(const std::vector<std::string>& v);
std::string array_literal(const std::vector<bool>& v);

class result {
 public:
  explicit result(pg_result* r) : r_(r) {}
  ~result();
  result(result&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  result& operator=(result&& o) noexcept;
  result(const result&) = delete;
  result& operator=(const result&) = delete;

  int rows() const;
  bool is_null(int row, int col) const;
  std::string_view text(int row, int col) const;
  double real(int row, int col) const;  // throws pg_error on a malformed number
  std::int64_t integer(int row, int col) const;
  bool boolean(int row, int col) const;  // 't' / 'f'
  std::optional<double> real_or_null(int row, int col) const;
  // Rows an INSERT/UPDATE/DELETE touched.
  std::int64_t affected() const;

 private:
  pg_result* r_;
};

class connection {
 public:
  // `url`: a libpq connection string or URI. Throws pg_error when it cannot connect.
  explicit connection(const std::string& url);
  ~connection();
  connection(connection&& o) noexcept : c_(o.c_) { o.c_ = nullptr; }
  connection(const connection&) = delete;
  connection& operator=(const connection&) = delete;

  // Static SQL without parameters (schema migrations, BEGIN/COMMIT). Throws pg_error.
  void exec(const std::string& sql);
  // One statement with $1..$n. Throws pg_error.
  result query(const std::string& sql, const std::vector<param>& params = {});
  template <class... A>
  result run(const std::string& sql, const A&... args) {
    return query(sql, std::vector<param>{to_param(args)...});
  }
  // Whether the connection is still usable (not broken by a lost server).
  bool ok() const;

 private:
  pg_conn* c_;
};

}  // namespace insoled::db::pg
