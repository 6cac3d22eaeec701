// http_session<plain_stream>: its instantiation (http_session_impl.hpp says why it has a file of its own).
#include "server/http/http_session_impl.hpp"

namespace insoled::server::http {

template class http_session<plain_stream>;

}  // namespace insoled::server::http
