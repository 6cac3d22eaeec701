// `insoled decode [--text] [--height M] FILE|-`: a binary (PROTOCOL.md section 2) or text
// (section 3) frame stream to a recording (section 5) on stdout, forces calibrated with the
// default divider model, t_s from the device clock relative to the first good frame (see
// core/wire/device_time.hpp for repeated and restarted clocks). At the end one JSON line of counters
// goes to stderr: the six of the issue first, then bad_lines (text format), duplicates and
// clock_resets.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/insole/calibration.hpp"
#include "core/insole/sensor_layout.hpp"
#include "core/recording/recording_writer.hpp"
#include "core/wire/binary_frame_parser.hpp"
#include "core/wire/device_time.hpp"
#include "core/wire/text_frame_parser.hpp"
#include "server/cli/commands.hpp"

namespace insoled::server::cli {

namespace {

struct decode_options {
  std::string path;
  bool text = false;
  double height_m = 0;  // 0: not given, no height_m in the header
};

// Feeds the whole input to `parser` in blocks and hands every good frame to `on_frame`.
template <class Parser, class OnFrame>
void decode_stream(std::FILE* in, const std::string& name, Parser& parser, OnFrame&& on_frame) {
  std::vector<std::uint8_t> block(1 << 16);
  std::vector<core::raw_frame> frames;
  for (;;) {
    const std::size_t n = std::fread(block.data(), 1, block.size(), in);
    if (n > 0) {
      frames.clear();
      parser.feed(std::span<const std::uint8_t>(block.data(), n), frames);
      for (const auto& f : frames) on_frame(f);
    }
    if (n < block.size()) {
      if (std::ferror(in)) throw std::runtime_error(name + ": read failed: " + std::strerror(errno));
      frames.clear();
      parser.finish(frames);  // a last line without a newline, a truncated last frame
      for (const auto& f : frames) on_frame(f);
      return;
    }
  }
}

std::string counters_json(const core::frame_counters& c, std::uint64_t duplicates, std::uint64_t clock_resets) {
  return "{\"frames\":" + std::to_string(c.frames) + ",\"crc_errors\":" + std::to_string(c.crc_errors) +
         ",\"bad_version\":" + std::to_string(c.bad_version) + ",\"out_of_range\":" + std::to_string(c.out_of_range) +
         ",\"bytes_skipped\":" + std::to_string(c.bytes_skipped) +
         ",\"lost_samples\":" + std::to_string(c.lost_samples) + ",\"bad_lines\":" + std::to_string(c.bad_lines) +
         ",\"duplicates\":" + std::to_string(duplicates) + ",\"clock_resets\":" + std::to_string(clock_resets) + "}";
}

template <class Parser>
int decode_with(Parser& parser, const decode_options& o) {
  std::FILE* in = stdin;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(nullptr, &std::fclose);
  const std::string name = o.path == "-" ? "stdin" : o.path;
  if (o.path != "-") {
    file.reset(std::fopen(o.path.c_str(), "rb"));
    if (!file) throw std::runtime_error(o.path + ": cannot open: " + std::strerror(errno));
    in = file.get();
  }

  core::recording_header h;
  if (o.height_m > 0) h.height_m = o.height_m;
  h.extra["source"] = std::string("insoled decode (") + (o.text ? "text" : "binary") + " frames)";
  core::recording_writer writer(std::cout);
  writer.write_header(h);

  const core::calibration cal;
  core::device_time clock;
  std::uint64_t duplicates = 0;
  bool have_last = false;
  std::uint16_t last_seq = 0;
  std::uint32_t last_t_ms = 0;
  decode_stream(in, name, parser, [&](const core::raw_frame& f) {
    // A frame repeated by the link (same seq and device time) is one sample, not two.
    if (have_last && f.seq == last_seq && f.t_ms == last_t_ms) {
      ++duplicates;
      return;
    }
    have_last = true;
    last_seq = f.seq;
    last_t_ms = f.t_ms;
    core::recorded_sample s;
    s.t_s = static_cast<double>(clock.elapsed_ms(f.t_ms, f.seq)) / 1000.0;
    s.force_n = cal.to_newtons(f.adc);
    writer.write(s);
  });
  writer.flush();
  std::cerr << counters_json(parser.counters(), duplicates, clock.clock_resets()) << "\n";
  return std::cout ? exit_ok : exit_failure;
}

int run_decode(const decode_options& o) {
  if (o.text) {
    core::text_frame_parser parser;
    return decode_with(parser, o);
  }
  core::binary_frame_parser parser;
  return decode_with(parser, o);
}

}  // namespace

void add_decode_command(CLI::App& app, command_registry& out) {
  auto o = std::make_shared<decode_options>();
  auto* sub = app.add_subcommand("decode", "Decode a binary (or text) frame stream into a recording on stdout");
  sub->add_option("input", o->path, "Frame stream file, or - for stdin")->required();
  sub->add_flag("--text", o->text, "Input is the text line format (PROTOCOL.md section 3)");
  sub->add_option("--height", o->height_m,
                  "Wearer's height in metres, written as height_m; without it summarize, factors and import refuse "
                  "the recording until a '# height_m:' line is added")
      ->check(CLI::Range(core::min_height_m, core::max_height_m));
  out.push_back({sub, [o] { return run_decode(*o); }});
}

}  // namespace insoled::server::cli
