#pragma once
// How much a log line matters, from every layer that logs: the configuration's logging.level, the
// storage thread's log sink and the daemon's log (server/base/log.hpp) all use this one enum.

namespace insoled::core {

enum class log_level { debug, info, warning, error };

}  // namespace insoled::core
