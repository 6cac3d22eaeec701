#include "core/recording/recording_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

#include "core/recording/recording_row_parser.hpp"

namespace insoled::core {
namespace {

constexpr std::string_view utf8_bom = "\xef\xbb\xbf";

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Six significant digits, for steps computed from two times (0.019999999999999997 reads 0.02).
std::string rounded(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

recording_reader::recording_reader(std::istream& in, std::string name) : lines_(in), name_(std::move(name)) {}

bool recording_reader::fail(std::uint64_t line, line_problem problem) {
  error_ = recording_error{name_, line, problem.column, std::move(problem.message)};
  phase_ = phase::done;
  return false;
}

bool recording_reader::fail_rate() {
  return fail(lines_.line(), {1, "expected rows 1/fs_hz = " + shortest(1 / header().fs_hz) + " s apart (fs_hz " +
                                     shortest(header().fs_hz) + "), got no step shorter than " + rounded(min_step_s_) +
                                     " s in the first " + std::to_string(steps_) + ": does fs_hz match the rows?"});
}

bool recording_reader::read_header() {
  if (phase_ != phase::header) return header_ok_;
  std::optional<std::string_view> text;
  while ((text = lines_.next()) && !text->empty() && text->front() == '#') {
    if (auto p = header_parser_.comment_line(*text, lines_.line())) return fail(lines_.line(), *p);
  }
  if (!text) {
    if (lines_.problem()) return fail(lines_.line(), *lines_.problem());
    if (lines_.line() == 0)
      return fail(1, {1, "expected \"# insole-recording: 1\" or the header row, got an empty file"});
    return fail(lines_.line() + 1, {1, "expected the header row, got end of file"});
  }
  if (text->empty()) return fail(lines_.line(), {1, "expected the header row, got an empty line"});
  if (lines_.line() == 1 && text->starts_with(utf8_bom))
    return fail(1, {1, "expected UTF-8 text without a byte order mark, got \"\\xef\\xbb\\xbf\""});
  if (auto p = header_parser_.header_row(*text)) return fail(lines_.line(), *p);
  phase_ = phase::samples;
  header_ok_ = true;
  return true;
}

bool recording_reader::next(recorded_sample& out) {
  if (phase_ == phase::header && !read_header()) return false;
  if (phase_ == phase::done) return false;
  for (;;) {
    const auto text = lines_.next();
    if (!text) {
      if (lines_.problem()) return fail(lines_.line(), *lines_.problem());
      if (steps_ >= min_steps_to_judge_rate && steps_ < steps_to_see_one_period && !saw_one_period_) return fail_rate();
      phase_ = phase::done;  // blank lines at the end are fine
      return false;
    }
    if (text->empty()) {
      if (pending_blank_line_ == 0) pending_blank_line_ = lines_.line();
      continue;
    }
    if (pending_blank_line_ != 0) return fail(pending_blank_line_, {1, "expected a sample row, got an empty line"});
    if (text->front() == '#')
      return fail(lines_.line(), {1,
                                  "expected a sample row, got a \"#\" line (comments come "
                                  "before the header row)"});
    if (auto p = parse_sample_row(*text, header().has_state_column, out)) return fail(lines_.line(), *p);
    if (last_t_s_ && !(out.t_s > *last_t_s_))
      return fail(lines_.line(), {1, "expected t_s > " + shortest(*last_t_s_) + " (the row before), got " +
                                         detail::quoted(text->substr(0, text->find(',')))});
    // The rows must come at fs_hz: no step shorter than a period, and (holes aside) steps of one
    // period: a header that disagrees with its rows would misplace every window.
    if (last_t_s_) {
      const double period_s = 1 / header().fs_hz, step_s = out.t_s - *last_t_s_;
      if (step_s < 0.9 * period_s)
        return fail(lines_.line(),
                    {1, "expected t_s >= " + shortest(*last_t_s_ + period_s) + " (the row before + 1/fs_hz, fs_hz " +
                            shortest(header().fs_hz) + "; does fs_hz match the rows?), got " +
                            detail::quoted(text->substr(0, text->find(',')))});
      if (std::abs(step_s - period_s) <= 0.1 * period_s) saw_one_period_ = true;
      min_step_s_ = std::min(min_step_s_, step_s);
      if (++steps_ == steps_to_see_one_period && !saw_one_period_) return fail_rate();
    }
    ++rows_;
    last_t_s_ = out.t_s;
    return true;
  }
}

recording read_recording(std::istream& in, const std::string& name) {
  recording_reader reader(in, name);
  recording rec;
  rec.name = name;
  if (!reader.read_header()) throw recording_format_error(*reader.error());
  rec.header = reader.header();
  recorded_sample s;
  while (reader.next(s)) rec.samples.push_back(s);
  if (reader.error()) throw recording_format_error(*reader.error());
  return rec;
}

recording read_recording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw recording_format_error(
        {path, 0, 0, std::string("expected a readable file, got \"") + std::strerror(errno) + "\""});
  if (std::filesystem::is_directory(path))  // opens, but every read fails
    throw recording_format_error({path, 0, 0, "expected a readable file, got a directory"});
  return read_recording(in, path);
}

}  // namespace insoled::core
