#pragma once
// Fits a whole model (TAM, COP_W threshold, ANN, off-feet load, post-filters) from labelled
// recordings, split by recording, never by sample (METHOD.md section 3), and reports it on the
// held-out test recordings.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/classify/ann_training.hpp"
#include "core/classify/force_augmentation.hpp"
#include "core/classify/method.hpp"
#include "core/classify/model.hpp"
#include "core/recording/recording.hpp"

namespace insoled::core {

struct training_options {
  std::uint64_t seed = 1;               // the split, the ANN's initialisation and batch order
  double test_fraction = 80.0 / 280.0;  // the paper's 80 of 280 trials
  double validation_fraction = 0.15;    // of the rest: early stopping and the post-filter choice
  factor_params factors;                // window, contact threshold, COP low-pass
  // The COP_W threshold's own factors (model::cop_w_factors); unset: `factors`.
  std::optional<factor_params> cop_w_factors;
  double off_feet_fraction = off_feet_params{}.fraction;
  // off_feet_params::learn_blocks of the model: the off-feet rule learns the wearer's own load
  // from the last this many on-feet blocks of 1 s (600 = 10 minutes). 0 = the cohort's load.
  std::size_t off_feet_learn_blocks = 600;
  // off_feet_params::stepping_hold_n: off feet only after this many samples without a step
  // (300 = 3 s; 0 = the mean-load rule alone).
  std::size_t off_feet_stepping_hold_n = 300;
  ann_training_options ann;  // its seed is replaced by `seed`
  // Augmentation of the ANN's training recordings (not the validation or test ones): each one's
  // GRF input is multiplied by a gain drawn log-uniformly from [1 / (1 + s), 1 + s], seeded, so the
  // network cannot lean on the absolute load, which varies with the wearer's weight and the insole.
  // The COPs and COP_W do not change with a gain on all forces. 0 = off.
  double grf_gain_spread = 0.4;
  // Augmentation at the force level (core/classify/force_augmentation.hpp): each ANN training recording is
  // replaced, with chance `ann_force_augmentation_share` (seeded), by a copy as another insole would
  // have measured it (per-sensor gains and preloads, a dead sensor, noise), whose factors are
  // computed again from its forces. Validation, test and the fits of TAM, the COP_W threshold and
  // the off-feet load keep the recordings as they are. Off unless ann_force_augmentation is enabled()
  // and the share > 0.
  force_augmentation ann_force_augmentation;
  double ann_force_augmentation_share = 0.5;
  // true: the chosen recordings are kept and their copies added (more samples, longer training);
  // false: the copies replace them.
  bool ann_force_augmentation_adds = false;
  // The ANN's training and validation samples leave out those within this many seconds of a
  // reference change between standing and walking. Where exactly a walk starts and ends is the
  // least certain part of any labelling (trunk motion in the paper, foot contacts in gaitpdb,
  // a model in the simulator), and a network fitted to one rule's first and last steps learns to
  // call real double support standing. The evaluation still scores every labelled sample.
  // 0 = off (every labelled sample trains, as in the paper; the default).
  double transition_guard_s = 0;
  // true: the ANN's training and validation samples leave out those whose own GRF is below the
  // off-feet threshold (as until issue 13); false: every labelled sample, as the ANN classifies
  // every sample in use (the stepping off-feet rule leaves a light walking sample to the method).
  bool ann_leaves_out_light_samples = true;
  // The post-filters' bridge (core/classify/run_bridge.hpp) in seconds, the same for every method: runs of
  // standing inside walking, or of walking inside standing, shorter than this take the state
  // around them. Not fitted: a walk cannot stop and start again faster (gait termination takes
  // the last step and the settling, initiation the anticipatory adjustments, each some 0.5 s),
  // so a shorter standing run inside a walk is a turn, a hesitation or a long double support,
  // which the labels (trunk moving) call walking. With a bridge every method's post-filter is
  // on (the grid then picks the rest on the validation recordings). 0 = no bridge: a filter only
  // where the validation recordings prefer one.
  double bridge_s = 0.6;
  // ... where the state around the short run then holds for at least this long (run_bridge.hpp).
  double bridge_confirm_s = 0.1;
  // The post-filters' step veto (core/classify/step_veto.hpp) in seconds, the same for every method,
  // set after the grid's choice (not fitted, and not part of it): a standing run at most this long
  // between two walking runs, with a step of the off-feet rule's detector in it, is walking from
  // that step on. A stop between two walks with a step inside it (the last step, settling, the
  // first step) takes longer; stepping in place, the quick steps of a turn and a sliding swing
  // foot do not. Needs off_feet.stepping_hold_n > 0 (no step is detected otherwise). 0 = off.
  double step_veto_s = 2.0;
  // The post-filters' step gate (core/classify/step_gate.hpp) in seconds, the same for every
  // method, set with the veto: walking with no step of that detector within step_gate_s before it
  // or step_gate_ahead_s after it is standing. Walking has a step every 0.3-0.8 s, a stand on a
  // light foot none. Not fitted (issue 13 part 2, docs/classifiers.md). Both 0 = off.
  double step_gate_s = 1.5;
  double step_gate_ahead_s = 0.5;
  std::string date_utc;           // stored in the provenance
  std::vector<std::string> data;  // what the recordings came from, for the provenance
};

// The recordings of each part, as indices into the input.
struct recording_split {
  std::vector<std::size_t> train, validation, test;
};

// A seeded shuffle of 0..count-1: the first round(test_fraction count) are the test set (at least
// one when count >= 2 and test_fraction > 0), the next round(validation_fraction rest) the
// validation set (at least one when the rest has >= 2), the others train.
recording_split split_recordings(std::size_t count, double test_fraction, double validation_fraction,
                                 std::uint64_t seed);

// REQUIRES: every recording has height_m, and the training part holds both standing and walking
// labels. The model's provenance.reports hold the test figures of each method, unfiltered and,
// where the post-filter is on, filtered. `ann` (optional) receives the ANN's training result,
// its epoch history included.
model train_model(std::span<const recording> recordings, const training_options& options,
                  ann_training_result* ann = nullptr);

// Scores `method` of `m` on `recordings` (all of them). REQUIRES: every recording has height_m.
evaluation_summary evaluate_model(const model& m, classifier_method method, bool filtered,
                                  std::span<const recording> recordings);

}  // namespace insoled::core
