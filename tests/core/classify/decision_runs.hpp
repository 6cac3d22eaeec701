#pragma once
// Decision runs for the tests of the post-filter's stages that read steps (step_veto_test.cpp,
// step_gate_test.cpp): inputs written as runs of states with steps at given samples, a stage run
// over them sample by sample (what came out, and when), and one-character renderings for failure
// messages.

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "core/classify/model.hpp"
#include "core/classify/off_feet.hpp"
#include "core/recording/recording.hpp"

namespace insoled::test {

using core::state;
using core::step_left;
using core::step_right;

inline constexpr auto S = state::standing;
inline constexpr auto W = state::walking;
inline constexpr auto O = state::off_feet;

struct input {
  std::vector<state> states;
  std::vector<std::uint8_t> steps;  // the feet stepping at each sample (step_left | step_right)
};

// Runs of {state, length}; a step at every index in `step_at`, of the feet in turn (left first),
// or all of `one_foot` when it is given.
inline input make(std::initializer_list<std::pair<state, std::size_t>> runs,
                  std::initializer_list<std::size_t> step_at = {}, std::uint8_t one_foot = 0) {
  input in;
  for (const auto& [s, n] : runs) in.states.insert(in.states.end(), n, s);
  in.steps.assign(in.states.size(), 0);
  std::size_t nth = 0;
  for (std::size_t k : step_at) in.steps.at(k) = one_foot ? one_foot : nth++ % 2 ? step_right : step_left;
  return in;
}

inline std::vector<state> states(std::initializer_list<std::pair<state, std::size_t>> runs) {
  return make(runs).states;
}

struct released {
  std::vector<state> states;
  std::vector<std::size_t> pushed_at;  // how many inputs had been pushed when each came out
};

// Pushes every decision of `in` with its step into `b` (push(state, step), ready(), pop(),
// finish()), popping what is ready after each.
template <class Stage>
released run(Stage& b, const input& in) {
  released out;
  for (std::size_t i = 0; i < in.states.size(); ++i) {
    b.push(in.states[i], in.steps[i]);
    while (b.ready()) {
      out.states.push_back(b.pop());
      out.pushed_at.push_back(i + 1);
    }
  }
  b.finish();
  while (b.ready()) {
    out.states.push_back(b.pop());
    out.pushed_at.push_back(in.states.size());
  }
  return out;
}

// One character per sample, for failure messages: S W O; the steps as l, r, b (both) or '.'.
inline std::string text(const std::vector<state>& v) {
  std::string out;
  for (state s : v) out += s == S ? 'S' : s == W ? 'W' : 'O';
  return out;
}
inline std::string text(const std::vector<std::uint8_t>& steps) {
  std::string out;
  for (std::uint8_t b : steps) out += ".lrb"[b & 3];
  return out;
}

// A model for the pipeline tests of these stages on tests/support/synthetic_gait.hpp: TAM at
// 10 N per foot and the off-feet rule's step detector on a 70 N standing load (its steps feed
// the veto and the gate); the methods' filters are the test's to set.
inline core::model tam_stepping_model() {
  core::model m;
  m.group = "healthy";
  m.factors.contact_n = 5;
  m.off_feet.standing_load_n = 70;
  m.off_feet.stepping_hold_n = 200;
  m.tam = {10, 10};
  return m;
}

}  // namespace insoled::test
