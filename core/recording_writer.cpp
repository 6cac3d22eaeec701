#include "core/recording_writer.hpp"

#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace insoled::core {
namespace {

constexpr std::size_t buffer_bytes = std::size_t{1} << 16;
// A row at most: 11 numbers of at most 24 characters ("-2.2250738585072014e-308"), 11 commas,
// a state and a newline.
constexpr std::size_t max_row_bytes = 11 * 24 + 11 + 2;

char* put_number(char* p, double v) {
  return std::to_chars(p, p + 32, v).ptr;
}

std::string number(double v) {
  char text[32];
  return std::string(text, put_number(text, v));
}

}  // namespace

recording_writer::recording_writer(std::ostream& out) : out_(out), buf_(buffer_bytes) {}

recording_writer::~recording_writer() {
  try {
    flush();
  } catch (...) {  // a stream with exceptions enabled must not take the destructor with it
  }
}

void recording_writer::write_header(const recording_header& h) {
  assert(h.version == 1);
  put("# insole-recording: 1\n");
  if (!h.subject.empty()) put("# subject: " + h.subject + "\n");
  if (!h.group.empty()) put("# group: " + h.group + "\n");
  if (h.height_m) put("# height_m: " + number(*h.height_m) + "\n");
  put("# fs_hz: " + number(h.fs_hz) + "\n");
  for (const auto& [key, value] : h.extra) put("# " + key + ": " + value + "\n");
  put("t_s");
  for (const auto name : sensor_names) {
    put(",");
    put(name);
  }
  put(h.has_state_column ? ",state\n" : "\n");
  has_state_column_ = h.has_state_column;
}

void recording_writer::write(const recorded_sample& s) {
  if (buf_.size() - used_ < max_row_bytes) drain();
  char* p = buf_.data() + used_;
  assert(std::isfinite(s.t_s) && s.t_s >= 0);
  p = put_number(p, s.t_s);
  for (const double f : s.force_n) {
    assert(std::isfinite(f) && f >= 0);
    *p++ = ',';
    p = put_number(p, f);
  }
  if (has_state_column_) {
    assert(s.state == no_state || (s.state >= 0 && s.state <= 2));
    *p++ = ',';
    if (s.state != no_state) *p++ = static_cast<char>('0' + s.state);
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buf_.data());
}

void recording_writer::put(std::string_view text) {
  if (buf_.size() - used_ < text.size()) drain();
  if (text.size() > buf_.size()) {
    out_.write(text.data(), static_cast<std::streamsize>(text.size()));
    return;
  }
  std::memcpy(buf_.data() + used_, text.data(), text.size());
  used_ += text.size();
}

void recording_writer::drain() {
  out_.write(buf_.data(), static_cast<std::streamsize>(used_));
  used_ = 0;
}

void recording_writer::flush() {
  drain();
  out_.flush();
}

void write_recording(const std::string& path, const recording& rec) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  {
    recording_writer w(out);
    w.write_header(rec.header);
    for (const auto& s : rec.samples) w.write(s);
    w.flush();
  }
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

}  // namespace insoled::core
