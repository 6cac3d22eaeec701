#include "server/cli/recording_inputs.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/recording/recording_reader.hpp"

namespace insoled::server::cli {

namespace fs = std::filesystem;

std::vector<core::recording> read_recording_inputs(const std::vector<std::string>& args, bool need_height) {
  std::vector<std::string> files;
  for (const auto& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(a))
        if (e.is_regular_file() && e.path().extension() == ".csv") found.push_back(e.path().string());
      if (found.empty()) throw std::runtime_error(a + ": no .csv recordings in this folder");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(a, ec)) {
      files.push_back(a);
    } else {
      throw std::runtime_error(a + ": no such file or folder");
    }
  }
  std::vector<core::recording> out;
  out.reserve(files.size());
  for (const auto& f : files) {
    out.push_back(core::read_recording(f));
    if (need_height && !out.back().header.height_m)
      throw std::runtime_error(f + ": no `# height_m:` line; the sensor geometry needs the wearer's height");
  }
  return out;
}

}  // namespace insoled::server::cli
