# The home's uplink to the clinic hub: the outbox's sender on its own thread, the batch format,
# a bounded HTTP(S) client.
insoled_library(insoled_uplink server/uplink
  SOURCES
    host_lookup.cpp
    hub_client.cpp
    hub_url.cpp
    uplink_batch.cpp
    uplink_sender.cpp
  DEPS insoled_http insoled_records insoled_link insoled_server_base insoled_db insoled_config Boost::headers
       nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(insoled_uplink PRIVATE BOOST_BEAST_USE_STD_STRING_VIEW)
