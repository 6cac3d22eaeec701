#pragma once
// The bytes of a stream one sample at a time, for sources that pace them out themselves (replay,
// simulator). No I/O contract beyond open(): a feed may read a file, or compute its samples.

#include <boost/system/error_code.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace insoled::server {

class chunk_feed {
 public:
  virtual ~chunk_feed() = default;
  // (Re)starts the stream from its beginning. An error (a missing file) fails the link's open.
  virtual boost::system::error_code open() = 0;
  // Appends the bytes of the next sample to `out`; false at the end of the stream.
  virtual bool next(std::vector<std::uint8_t>& out) = 0;
  virtual std::string description() const = 0;
};

}  // namespace insoled::server
