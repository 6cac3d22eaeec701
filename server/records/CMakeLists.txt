# server/records: the record of daily living as JSON (episodes, gaps, daily summaries), written
# for the REST export, `insoled summarize` and the uplink, and read back, checked, by the hub's
# ingest. No Asio or Beast: the fuzz target `records` builds it alone (tests/fuzz/README.md).
insoled_library(insoled_records server/records
  SOURCES
    activity_json.cpp
    json_writer.cpp
    record_json.cpp
  DEPS insoled_daily insoled_insole nlohmann_json::nlohmann_json)
