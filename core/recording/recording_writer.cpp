#include "core/recording/recording_writer.hpp"

#include <cassert>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace insoled::core {

recording_writer::recording_writer(std::ostream& out) : out_(out) {}

void recording_writer::write_header(const recording_header& h) {
  assert(h.version == 1);
  out_.put("# insole-recording: 1\n");
  if (!h.subject.empty()) out_.put("# subject: " + h.subject + "\n");
  if (!h.group.empty()) out_.put("# group: " + h.group + "\n");
  if (h.height_m) out_.put("# height_m: " + shortest_decimal(*h.height_m) + "\n");
  out_.put("# fs_hz: " + shortest_decimal(h.fs_hz) + "\n");
  if (!h.start.empty()) out_.put("# start: " + h.start + "\n");
  for (const auto& [key, value] : h.extra) out_.put("# " + key + ": " + value + "\n");
  out_.put("t_s");
  for (const auto name : sensor_names) {
    out_.put(',');
    out_.put(name);
  }
  out_.put(h.has_state_column ? ",state\n" : "\n");
  has_state_column_ = h.has_state_column;
}

void recording_writer::write(const recorded_sample& s) {
  assert(std::isfinite(s.t_s) && s.t_s >= 0);
  out_.put_number(s.t_s);
  for (const double f : s.force_n) {
    assert(std::isfinite(f) && f >= 0);
    out_.put(',');
    out_.put_number(f);
  }
  if (has_state_column_) {
    out_.put(',');
    if (s.reference) out_.put(static_cast<char>('0' + static_cast<int>(*s.reference)));
  }
  out_.put('\n');
}

void recording_writer::flush() { out_.flush(); }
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
