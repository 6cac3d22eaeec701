# The command line: one file per `insoled` subcommand, and their shared helpers.
insoled_library(insoled_cli server/cli
  SOURCES
    apen_command.cpp
    auth_database.cpp
    byte_sink.cpp
    classify_command.cpp
    command_line.cpp
    config_flags.cpp
    decode_command.cpp
    evaluate_command.cpp
    export_command.cpp
    factors_command.cpp
    hub_command.cpp
    import_command.cpp
    importance_command.cpp
    model_summary.cpp
    password_prompt.cpp
    recording_inputs.cpp
    recording_pipeline.cpp
    recording_stream.cpp
    report_table.cpp
    run_command.cpp
    simulate_command.cpp
    simulate_day.cpp
    simulate_stream.cpp
    simulate_trials.cpp
    stop_signals.cpp
    summarize_command.cpp
    token_command.cpp
    train_command.cpp
    user_command.cpp
  DEPS insoled_daemon insoled_hub insoled_http insoled_records insoled_auth insoled_db insoled_config insoled_sim insoled_daily insoled_classify
       insoled_signal insoled_recording insoled_wire insoled_insole insoled_base CLI11::CLI11
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
