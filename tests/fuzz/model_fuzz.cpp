// libFuzzer target `model` (tests/fuzz/README.md): a model file (config/model_file.hpp), parsed as
// `classify --model` and the daemon parse it.
//
// Checked: parse_model either returns a model or throws model_file_error; a model it accepted
// writes back (model_to_json) to a file that parses again to the same text: what `train` saves,
// every reader reads.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/model_file.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  core::model m;
  try {
    m = config::parse_model(text, "fuzz.json");
  } catch (const config::model_file_error&) {
    return 0;
  }
  const std::string once = config::model_to_json(m);
  std::string twice;
  try {
    twice = config::model_to_json(config::parse_model(once, "written.json"));
  } catch (const config::model_file_error&) {
    fuzz::require(false, "a model that was accepted and written back parses again");
  }
  fuzz::require(once == twice, "writing a parsed model is a fixed point");
  return 0;
}
