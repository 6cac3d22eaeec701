# db: owns SQLite. RAII connection/statement/transaction, schema and migrations, the episode and
# summary store and its read-only readers for the server, the clinicians' users, sessions, tokens
# and access log, the raw samples' encoding, the storage thread, and the time-zone file loader.
# Depends on core's value types only.
find_package(SQLite3 REQUIRED)
insoled_library(insoled_db db
  SOURCES
    access_log_store.cpp
    connection.cpp
    episode_row.cpp
    episode_store.cpp
    episode_writer.cpp
    learnt_state_store.cpp
    meta.cpp
    outbox.cpp
    raw_minute_codec.cpp
    raw_minute_recorder.cpp
    reader_pool.cpp
    schema.cpp
    session_store.cpp
    statement.cpp
    store_reader.cpp
    summary_table.cpp
    time_zone_file.cpp
    token_store.cpp
    transaction.cpp
    user_store.cpp
  DEPS insoled_daily insoled_classify insoled_insole SQLite::SQLite3 Threads::Threads)
add_subdirectory(postgres)
