// libFuzzer target `config` (tests/fuzz/README.md): a configuration file and `--set` overrides,
// loaded as `insoled run --config FILE --set ...` loads them.
//
// Input: the file's bytes, then optionally a NUL byte and the overrides, one per line. The file
// is written to a private temporary folder (the loader reads a path). Checked: the loader either
// returns a configuration or throws config_error (one line, "config: ..."); anything else
// escaping it (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

#include "config/config_error.hpp"
#include "config/config_loader.hpp"
#include "tests/fuzz/fuzz_require.hpp"

using namespace insoled;

namespace {

const std::string& config_path() {
  static const std::string path = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("insoled-fuzz-config-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / "insoled.json").string();
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const auto nul = input.find('\0');
  {
    std::ofstream out(config_path(), std::ios::binary | std::ios::trunc);
    out << input.substr(0, nul);
  }
  std::vector<std::string> overrides;
  if (nul != std::string_view::npos) {
    std::string_view rest = input.substr(nul + 1);
    while (!rest.empty() && overrides.size() < 64) {
      const auto nl = rest.find('\n');
      overrides.emplace_back(rest.substr(0, nl));
      rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    }
  }
  try {
    (void)config::load_config(config_path(), overrides);
  } catch (const config::config_error& e) {
    fuzz::require(std::string_view(e.what()).starts_with("config: "), "a config_error says config:");
    fuzz::require(std::string_view(e.what()).find('\n') == std::string_view::npos ||
                      std::string_view(e.what()).find('\n') == std::string_view(e.what()).size() - 1,
                  "a config_error is one line");
  }
  return 0;
}
