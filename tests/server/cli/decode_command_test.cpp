// `insoled decode` end to end: frame streams built with the encoder, decoded by the binary.
#include <sstream>

#include <gtest/gtest.h>

#include "core/insole/calibration.hpp"
#include "core/recording/recording_reader.hpp"
#include "core/wire/frame_encoder.hpp"
#include "tests/support/process.hpp"

using namespace insoled;
using insoled::test::run_insoled;

namespace {

core::raw_frame frame(std::uint16_t seq, std::uint32_t t_ms) {
  core::raw_frame f;
  f.flags = core::flag_left_link_up;
  f.seq = seq;
  f.t_ms = t_ms;
  for (std::size_t i = 0; i < core::sensor_count; ++i) f.adc[i] = static_cast<std::uint16_t>(100 * (i + 1) + seq % 50);
  return f;
}

std::string binary(const core::raw_frame& f) {
  const auto b = core::encode_binary_frame(f);
  return std::string(b.begin(), b.end());
}

core::recording parse(const std::string& text) {
  std::istringstream in(text);
  return core::read_recording(in, "stdout");
}

}  // namespace

TEST(decode_command, binary_stream_with_garbage_loss_and_wraps_becomes_a_recording) {
  std::string stream = "\x01\x02garbage\xa5";  // leading garbage, a lone first sync byte
  stream += binary(frame(65534, 4294967280u));
  stream += binary(frame(65535, 4294967290u));
  std::string bad = binary(frame(0, 4));
  bad[12] ^= 0x40;  // corrupted payload: CRC error
  stream += bad;
  stream += binary(frame(1, 14));  // seq and t_ms both wrapped; seq 0 lost
  stream += binary(frame(1, 14));  // repeated by the link
  stream += binary(frame(5, 54));  // 2, 3, 4 lost
  const auto r = run_insoled({"decode", "--height", "1.62", "-"}, stream);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "{\"frames\":5,\"crc_errors\":1,\"bad_version\":0,\"out_of_range\":0,\"bytes_skipped\":42,"
            "\"lost_samples\":4,\"bad_lines\":0,\"duplicates\":1,\"clock_resets\":0}\n");
  const auto rec = parse(r.out);
  ASSERT_TRUE(rec.header.height_m.has_value());
  EXPECT_DOUBLE_EQ(*rec.header.height_m, 1.62);
  ASSERT_EQ(rec.samples.size(), 4u);
  const double t[] = {0, 0.01, 0.03, 0.07};
  const core::calibration cal;
  const std::uint16_t seqs[] = {65534, 65535, 1, 5};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(rec.samples[k].t_s, t[k]);
    EXPECT_FALSE(rec.samples[k].reference);
    EXPECT_EQ(rec.samples[k].force_n, cal.to_newtons(frame(seqs[k], 0).adc));
  }
}

TEST(decode_command, text_stream_counts_bad_lines) {
  const std::string stream = core::encode_text_line(frame(7, 1000)) + "not,a,line\n" /* 11 bytes */ +
                             core::encode_text_line(frame(8, 1010)) + "9,1020,1,2,3,4,5,6,7,8,9,4096\n" /* 30 bytes */ +
                             core::encode_text_line(frame(10, 1030));
  const auto r = run_insoled({"decode", "--text", "-"}, stream);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "{\"frames\":3,\"crc_errors\":0,\"bad_version\":0,\"out_of_range\":1,\"bytes_skipped\":41,"
            "\"lost_samples\":1,\"bad_lines\":1,\"duplicates\":0,\"clock_resets\":0}\n");
  const auto rec = parse(r.out);
  EXPECT_FALSE(rec.header.height_m.has_value());
  ASSERT_EQ(rec.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(rec.samples[2].t_s, 0.03);
}

TEST(decode_command, missing_file_is_one_line_and_exit_1) {
  const auto r = run_insoled({"decode", "/nonexistent/stream.bin"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "insoled decode: /nonexistent/stream.bin: cannot open: No such file or directory\n");
}

TEST(decode_command, random_bytes_never_crash) {
  std::string noise(200000, '\0');
  std::uint32_t x = 1;
  for (auto& c : noise) {
    x = x * 1103515245u + 12345u;
    c = static_cast<char>(x >> 24);
  }
  for (std::size_t k = 0; k < noise.size(); k += 997) noise[k] = '\xa5', noise[k + 1] = '\x5a';
  for (const char* fmt : {"--text", "--height=1.7"}) {
    const auto r = run_insoled({"decode", fmt, "-"}, noise);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("\"frames\":0"), std::string::npos) << r.err;
  }
}

TEST(decode_command, a_last_text_line_without_a_newline_is_decoded) {
  std::string last = core::encode_text_line(frame(9, 1020));
  last.pop_back();  // no "\n"
  const auto r = run_insoled({"decode", "--text", "-"},
                             core::encode_text_line(frame(7, 1000)) + core::encode_text_line(frame(8, 1010)) + last);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "{\"frames\":3,\"crc_errors\":0,\"bad_version\":0,\"out_of_range\":0,\"bytes_skipped\":0,"
            "\"lost_samples\":0,\"bad_lines\":0,\"duplicates\":0,\"clock_resets\":0}\n");
  EXPECT_EQ(parse(r.out).samples.size(), 3u);
}

TEST(decode_command, a_truncated_last_frame_counts_in_bytes_skipped) {
  const auto r = run_insoled({"decode", "-"}, binary(frame(7, 1000)) + binary(frame(8, 1010)).substr(0, 20));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err,
            "{\"frames\":1,\"crc_errors\":0,\"bad_version\":0,\"out_of_range\":0,\"bytes_skipped\":20,"
            "\"lost_samples\":0,\"bad_lines\":0,\"duplicates\":0,\"clock_resets\":0}\n");
}

TEST(decode_command, a_glitched_text_stamp_with_consecutive_seq_makes_no_gap) {
  const auto r = run_insoled({"decode", "--text", "-"},
                             core::encode_text_line(frame(298, 2980)) + core::encode_text_line(frame(299, 2990)) +
                                 core::encode_text_line(frame(300, 5)) + core::encode_text_line(frame(301, 3010)));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rec = parse(r.out);
  ASSERT_EQ(rec.samples.size(), 4u);
  EXPECT_DOUBLE_EQ(rec.samples[3].t_s, 0.03);
  EXPECT_NE(r.err.find("\"clock_resets\":1"), std::string::npos) << r.err;
}
