# `insoled hub`: the clinic's server over PostgreSQL, its store, access gate, ingest and admin.
insoled_library(insoled_hub server/hub
  SOURCES
    hub_admin.cpp
    hub_main.cpp
    ingest_handler.cpp
    pg_account_admin.cpp
    pg_gate.cpp
    pg_login_limiter.cpp
    pg_wearer_store.cpp
  DEPS insoled_http insoled_records insoled_auth insoled_server_base insoled_pg insoled_db insoled_config insoled_daily
       Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(insoled_hub PRIVATE INSOLED_VERSION="${PROJECT_VERSION}" BOOST_BEAST_USE_STD_STRING_VIEW)
