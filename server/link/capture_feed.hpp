#pragma once
// Replay of a captured stream: the bytes exactly as an insole sent them (binary frames or text
// lines, garbage included), one sample's worth at a time: 32 bytes, or up to and including the
// next newline (at most 258 bytes, so a capture without newlines still moves on).

#include <fstream>
#include <string>

#include "config/daemon_config.hpp"
#include "server/link/chunk_feed.hpp"

namespace insoled::server {

class capture_feed final : public chunk_feed {
 public:
  capture_feed(std::string path, config::frame_format format);

  boost::system::error_code open() override;
  bool next(std::vector<std::uint8_t>& out) override;
  std::string description() const override;

 private:
  std::string path_;
  config::frame_format format_;
  std::ifstream in_;
};

}  // namespace insoled::server
