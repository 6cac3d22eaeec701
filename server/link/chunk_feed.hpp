#pragma once
// The bytes of a stream one sample at a time, for sources that pace them out themselves (replay,
// simulator). No I/O contract beyond open(): a feed may read a file, or compute its samples.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <boost/system/error_code.hpp>

namespace insoled::server {

class chunk_feed {
 public:
  virtual ~chunk_feed() = default;
  // (Re)starts the stream from its beginning. An error (a missing file) fails the link's open.
  virtual boost::system::error_code open() = 0;
  // Appends the bytes of the next sample to `out`; false at the end of the stream.
  virtual bool next(std::vector<std::uint8_t>& out) = 0;
  virtual std::string description() const = 0;

  // For a feed of stored data (a replay): the wall-clock time (s since the Unix epoch) of its
  // first sample, valid after a successful open(). The link stamps each later sample with this
  // plus its device clock's time since the first one (t_ms, PROTOCOL.md section 2), so that the
  // speed at which it is read changes no time stamp. nullopt: stamp samples as they arrive.
  virtual std::optional<double> timeline_start_s() const { return std::nullopt; }
  // After open() failed or next() returned false: why the data has ended for good (the end of
  // the file, or what is wrong with it), so that the link reports the source finished instead of
  // opening it again. nullopt: the end or the failure may pass (a file not there yet).
  virtual std::optional<std::string> finished() const { return std::nullopt; }
};

}  // namespace insoled::server
