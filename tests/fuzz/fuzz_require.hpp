#pragma once
// The property check of the fuzz targets: a broken property is a finding, reported like a crash
// (message on stderr, then abort, so that libFuzzer keeps the input and the replay test fails).

#include <cstdio>
#include <cstdlib>

namespace insoled::fuzz {

inline void require(bool holds, const char* property) {
  if (holds) return;
  std::fprintf(stderr, "fuzz property broken: %s\n", property);
  std::abort();
}

}  // namespace insoled::fuzz
