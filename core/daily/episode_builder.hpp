#pragma once
// The episode builder: classified samples in, cleaned episodes and data gaps out, as a stream.
//
// Cleaning (rules in episode_rules.hpp, rationale in docs/episodes.md): samples of the open
// episode's state extend it. Samples of other states collect in a "tail" behind it; the tail
// becomes an episode of its own, of the state most of its samples have, once it has lasted
// max(min_duration of that state, merge_gap) (and, for walking, counted min_walking_steps), unless
// flickers of the open state in it are as many. When the open state comes back and holds for
// settle_s, the tail is absorbed: a pause shorter than the merge gap does not split a walk, a
// flicker is not an episode, and a noisy classifier's odd sample does not stop a change.
//
// Memory is O(1) in the length of the stream: a handful of accumulators, no sample is kept.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/classify/classified_sample.hpp"
#include "core/daily/episode.hpp"
#include "core/daily/episode_rules.hpp"
#include "core/daily/step_detector.hpp"

namespace insoled::core {

class episode_builder {
 public:
  // `classifier` names the classifier whose decisions are pushed; it is copied into episodes.
  explicit episode_builder(episode_rules rules = {}, std::string classifier = {});

  // One sample. REQUIRES: samples in order of t_s; a sample not later than the previous one is
  // dropped and counted (dropped_samples()). Not thread-safe: one caller at a time.
  builder_step push(const classified_sample& s);

  // Ends the stream: closes the episode in progress at its last sample (cut short) and returns
  // it. The builder starts afresh afterwards.
  builder_step finish();

  // The episode in progress as it would be closed now (cut short, ending at the end of the last
  // sample, with the unconfirmed tail absorbed); nothing before the first sample or after finish().
  // For live status and for checkpointing against a crash.
  std::optional<episode> in_progress() const;

  // Later episodes carry this classifier name (the open one too, when it closes).
  void set_classifier(std::string name) { classifier_ = std::move(name); }

  std::uint64_t dropped_samples() const { return dropped_; }
  const episode_rules& rules() const { return rules_; }

 private:
  struct accumulator {
    double start_t_s = 0;
    double last_t_s = 0;  // time of the last sample added
    long steps = 0;
    double confidence_sum = 0;
    std::uint16_t faulty_sensors = 0;  // OR of the samples' masks
    std::uint64_t samples = 0;
    double gap_s = 0;
    std::array<std::uint64_t, 3> samples_by_state{};  // indexed by the state code (PROTOCOL.md section 6)

    bool empty() const { return samples == 0; }
    void add(const classified_sample& s, int strikes);
    void absorb(const accumulator& other);
    // The state with the most samples, `except` left out.
    state dominant(std::optional<state> except = std::nullopt) const;
  };

  void add_sample(const classified_sample& s, int strikes, std::optional<gap> hole);
  episode make_episode(state st, const accumulator& a, double end_t_s, bool cut_short) const;
  std::optional<episode> flush();
  bool tail_confirmed(double now_t_s) const;

  episode_rules rules_;
  std::string classifier_;
  step_detector left_, right_;
  std::optional<state> open_state_;  // state of the open episode, if any
  accumulator open_;                 // the open episode (valid when open_state_)
  accumulator tail_;                 // samples of other states behind it (with flickers of its own)
  accumulator back_;                 // the open state again after the tail, not yet long enough
  std::optional<double> last_t_s_;   // last accepted sample
  std::uint64_t dropped_ = 0;
};

}  // namespace insoled::core
