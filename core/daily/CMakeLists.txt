# Daily living (METHOD.md section 5): episodes and steps from classified samples, daily summaries,
# civil dates and time zones.
insoled_library(insoled_daily core/daily
  SOURCES
    activity_record.cpp
    civil_date.cpp
    day_summarizer.cpp
    episode_builder.cpp
    time_zone.cpp
    tzif_parser.cpp
    wall_time.cpp
  DEPS insoled_classify insoled_recording insoled_base)
