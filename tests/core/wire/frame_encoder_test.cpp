#include "core/wire/frame_encoder.hpp"

#include <gtest/gtest.h>

#include "core/wire/binary_frame.hpp"
#include "tests/core/wire/frame_test_support.hpp"

using namespace insoled::core;
using namespace insoled::core::test;

namespace {

// PROTOCOL.md section 2: version 1, flags 1, seq 513, t_ms 123456, adc 100, 200, ..., 1000.
const bytes protocol_example = {0xa5, 0x5a, 0x01, 0x01, 0x01, 0x02, 0x40, 0xe2, 0x01, 0x00, 0x64,
                                0x00, 0xc8, 0x00, 0x2c, 0x01, 0x90, 0x01, 0xf4, 0x01, 0x58, 0x02,
                                0xbc, 0x02, 0x20, 0x03, 0x84, 0x03, 0xe8, 0x03, 0xc1, 0xa4};

}  // namespace

TEST(frame_encoder, encodes_the_protocol_example_byte_exact) {
  EXPECT_EQ(binary(make_frame(513, 123456)), protocol_example);
}

TEST(frame_encoder, protocol_example_decodes_to_its_fields) {
  raw_frame f;
  ASSERT_EQ(decode_binary_frame(std::span<const std::uint8_t, 32>(protocol_example.data(), 32), f), frame_check::good);
  EXPECT_EQ(f, make_frame(513, 123456));
}

TEST(frame_encoder, leaves_lost_before_out_of_the_frame) {
  EXPECT_EQ(binary(make_frame(513, 123456, 100, 1, 42)), protocol_example);
}

TEST(frame_encoder, encodes_a_text_line) {
  EXPECT_EQ(encode_text_line(make_frame(513, 123456)), "513,123456,100,200,300,400,500,600,700,800,900,1000\n");
}

TEST(frame_encoder, encodes_the_largest_values_as_text) {
  raw_frame f;
  f.seq = 65535;
  f.t_ms = 4294967295u;
  f.adc.fill(4095);
  EXPECT_EQ(encode_text_line(f), "65535,4294967295,4095,4095,4095,4095,4095,4095,4095,4095,4095,4095\n");
}
