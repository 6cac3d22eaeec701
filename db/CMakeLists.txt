# db: owns SQLite. RAII connection/statement/transaction, schema and migrations, the episode and
# summary store, the raw samples' encoding, the storage thread, and the time-zone file loader.
# Depends on core's value types only.
find_package(SQLite3 REQUIRED)
insoled_library(insoled_db db
  SOURCES
  connection.cpp
  episode_store.cpp
  episode_writer.cpp
  raw_minute_codec.cpp
  raw_minute_recorder.cpp
  schema.cpp
  statement.cpp
  summary_table.cpp
  time_zone_file.cpp
  transaction.cpp
  DEPS insoled_daily insoled_classify insoled_insole SQLite::SQLite3 Threads::Threads)
