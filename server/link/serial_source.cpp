#include "server/link/serial_source.hpp"

#include <cerrno>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <boost/asio/buffer.hpp>
#include <boost/asio/post.hpp>

namespace insoled::server {

namespace {

speed_t speed_of(std::uint32_t baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    default: return B115200;
  }
}

}  // namespace

serial_source::serial_source(boost::asio::any_io_executor executor, std::string path, std::uint32_t baud)
    : descriptor_(executor), path_(std::move(path)), baud_(baud) {}

int serial_source::open_raw(boost::system::error_code& ec) const {
  const int fd = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    ec.assign(errno, boost::system::system_category());
    return -1;
  }
  termios t{};
  if (::tcgetattr(fd, &t) == 0) {
    ::cfmakeraw(&t);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cc[VMIN] = 1;
    t.c_cc[VTIME] = 0;
    ::cfsetispeed(&t, speed_of(baud_));
    ::cfsetospeed(&t, speed_of(baud_));
    if (::tcsetattr(fd, TCSANOW, &t) != 0) {
      ec.assign(errno, boost::system::system_category());
      ::close(fd);
      return -1;
    }
  }  // not a tty (a FIFO or file in a test): read it as it is
  return fd;
}

void serial_source::async_open(open_handler h) {
  boost::system::error_code ec;
  const int fd = open_raw(ec);
  if (fd >= 0) descriptor_.assign(fd, ec);
  boost::asio::post(descriptor_.get_executor(), [h = std::move(h), ec] { h(ec); });
}

void serial_source::async_read_some(std::span<std::uint8_t> buffer, read_handler h) {
  descriptor_.async_read_some(boost::asio::buffer(buffer.data(), buffer.size()), std::move(h));
}

void serial_source::close() {
  boost::system::error_code ignored;
  descriptor_.close(ignored);
}

std::string serial_source::description() const { return "serial " + path_ + " at " + std::to_string(baud_) + " baud"; }

}  // namespace insoled::server
