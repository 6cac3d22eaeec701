#include "db/time_zone_file.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "core/daily/tzif_parser.hpp"

namespace insoled::db {

core::time_zone load_time_zone(const std::string& name, const std::string& dir) {
  const bool well_formed = !name.empty() && name.front() != '/' && name.find("..") == std::string::npos;
  if (!well_formed) throw std::runtime_error("time zone: '" + name + "' is not an IANA zone name");
  const std::string path = dir + "/" + name;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("time zone: unknown zone '" + name + "' (no " + path + "; is tzdata installed?)");
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto tz = core::parse_tzif(name, std::as_bytes(std::span<const char>(bytes)));
  if (!tz) throw std::runtime_error("time zone: " + path + " is not a TZif file of version 2 or later");
  return std::move(*tz);
}

}  // namespace insoled::db
