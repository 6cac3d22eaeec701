#pragma once
// In-memory recordings for the reader and writer benchmarks.

#include <cstddef>
#include <istream>
#include <ostream>
#include <streambuf>
#include <string>

#include "core/recording/recording.hpp"

namespace insoled::bench {

// A read-only stream over bytes that stay where they are (no copy per iteration).
// REQUIRES: the bytes outlive the buffer.
class memory_buffer : public std::streambuf {
 public:
  explicit memory_buffer(const std::string& bytes) {
    char* p = const_cast<char*>(bytes.data());
    setg(p, p, p + bytes.size());
  }
};

// An output stream buffer that counts and drops what it is given.
class null_buffer : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    ++bytes;
    return traits_type::not_eof(c);
  }
};

// `rows` samples of walking-like forces at 100 Hz with a state column (empty in a third of the
// rows). With two_decimals the forces are rounded to 0.01 N like the real recordings; otherwise
// they are full doubles, as a simulator makes them.
core::recording make_bench_recording(std::size_t rows, bool two_decimals);

// The recording as recording_writer puts it on disk (shortest round-trip numbers).
std::string to_text(const core::recording& rec);

// The recording as the real recordings are written: every number with two decimals ("0.00").
std::string to_text_two_decimals(const core::recording& rec);

}  // namespace insoled::bench
