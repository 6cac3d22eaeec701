#pragma once
// Waiting on a condition in a test without sleeping for a fixed time: polls `done` every
// `poll` until it holds (true) or `timeout` passes (false).

#include <chrono>
#include <thread>

namespace insoled::test {

template <class F>
bool eventually(F done, std::chrono::milliseconds timeout,
                std::chrono::milliseconds poll = std::chrono::milliseconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(poll);
  }
  return true;
}

}  // namespace insoled::test
