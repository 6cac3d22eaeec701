# db/postgres: the clinic hub's PostgreSQL (libpq from Debian through pkg-config): RAII
# connection, parameterised queries, transactions, a connection pool, versioned migrations, and
# the hub's rows (wearers' records, accounts). Depends on core's value types only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
insoled_library(insoled_pg db/postgres
  SOURCES
    hub_accounts.cpp
    hub_records.cpp
    hub_schema.cpp
    pg_connection.cpp
    pg_pool.cpp
  DEPS insoled_daily PkgConfig::LIBPQ Threads::Threads)
