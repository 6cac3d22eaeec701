// stream_session<plain_stream>: its instantiation (stream_session_impl.hpp says why it has a file of its own).
#include "server/http/stream_session_impl.hpp"

namespace insoled::server::http {

template class stream_session<plain_stream>;

}  // namespace insoled::server::http
