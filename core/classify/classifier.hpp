#pragma once
// The interface every standing/walking classifier implements (METHOD.md section 3): streaming,
// one sample of factors in, one decision out.

#include <cstdint>
#include <memory>
#include <string_view>

#include "core/classify/off_feet.hpp"
#include "core/recording/recording.hpp"
#include "core/signal/factors.hpp"

namespace insoled::core {

struct classification {
  core::state state = core::state::standing;
  double walking_probability = 0;  // in [0, 1]; threshold methods give 0 or 1
  // The feet on which the off-feet rule's step detector (core/classify/off_feet.hpp) found a step
  // at this sample (step_left | step_right; 0: none); set by the classifiers of
  // make_classifier.hpp, read by the post-filter's step veto.
  std::uint8_t step = 0;
};

// Not thread-safe; one instance per stream.
class classifier {
 public:
  virtual ~classifier() = default;
  // Decides the state of the sample whose factors are `f` (computed by factor_stream with the
  // model's factor parameters). The classifiers of make_classifier.hpp decide off feet first,
  // with the model's off-feet rule; the bare methods (tam.hpp, cop_w_threshold.hpp, ann.hpp)
  // decide standing or walking only.
  virtual classification classify(const factor_values& f) = 0;
  // Forgets any history (post-filters), as for a new recording or after a link gap.
  virtual void reset() = 0;
  // "tam", "cop_w" or "ann".
  virtual std::string_view name() const = 0;
  // What it has learnt about the wearer (the off-feet rule's standing load), to be kept across
  // a restart; restore() puts it back. The bare methods learn nothing.
  virtual off_feet_learnt learnt() const { return {}; }
  virtual void restore(const off_feet_learnt&) {}
};

}  // namespace insoled::core
