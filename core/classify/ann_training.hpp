#pragma once
// Training of the ANN (METHOD.md section 3): weighted cross-entropy, Adam on shuffled
// mini-batches, early stopping on a validation set that the caller splits off by recording.
// Deterministic: the same data, options and seed give the same network bit for bit.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/classify/ann.hpp"

namespace insoled::core {

struct ann_training_options {
  std::uint64_t seed = 1;       // weight initialisation and batch order
  std::size_t max_epochs = 25;  // passes over the training set
  std::size_t patience = 4;     // stop after this many epochs without a better validation loss
  std::size_t batch_size = 512;
  // An epoch is at least this many mini-batches: a small training set (one real recording, some
  // 1000 samples, 2 batches a pass) is passed over several times per epoch, in a new seeded
  // order each time, so that its network is trained at all (with 2 batches per epoch, 25 epochs
  // were 50 Adam steps, and the ANN said walking everywhere). Sets of 200 x batch_size samples or
  // more (the default models: about a million) take one pass per epoch, as before.
  std::size_t min_batches_per_epoch = 200;
  double learning_rate = 0.01;      // Adam step size; halved after each epoch without improvement
  bool halve_learning_rate = true;  // false: the step size stays learning_rate throughout
  bool balance_classes = true;      // weight each class by N / (2 N_c): the score is the mean of
                                    // the two per-state accuracies, not the overall share
  // Train in standardised coordinates (each input minus its training mean, over its SD), the
  // result folded back into the paper's network (inputs over their largest |value|), so that the
  // model is stored and run as before. false: train on the max-abs inputs directly, as until
  // issue 13: there COP_LX and COP_RX (a few mm about +-0.15 m) live in 0.97..1.0, COP_dot and
  // COP_W (largest values 10-200 times their median) near 0, and the first layer learns them
  // slowly; early stopping then ends it underfitted (patients: training loss 0.018 against 0.013
  // standardised, standing 98.4 against 99.1 %; docs/classifiers.md, issue 13 part 2).
  bool standardise = true;
  // L2 penalty on the weights (not the biases): 0.5 * l2 * |W|^2 added to the mean loss.
  double l2 = 0;
  // The validation score that early stopping keeps the best of: the weighted cross-entropy, or the
  // mean of the two per-state accuracies (higher is better; ties keep the earlier epoch).
  enum class stop_on { loss, accuracy } stop = stop_on::loss;
};

// One epoch of training, as it went.
struct ann_epoch {
  double train_loss = 0;           // mean weighted cross-entropy of the epoch's mini-batches (no L2)
  double validation_loss = 0;      // after the epoch; 0 without a validation set
  double validation_accuracy = 0;  // mean of the per-state accuracies, 0..1; 0 without validation
  double learning_rate = 0;        // the step size the epoch ran with
};

struct ann_training_result {
  ann_network net;  // the network of the best validation epoch
  std::size_t epochs_run = 0;
  std::size_t best_epoch = 0;      // 1-based; 0 when there was no validation set
  double train_loss = 0;           // weighted cross-entropy of the last epoch
  double validation_loss = 0;      // weighted cross-entropy at best_epoch (0 without validation)
  std::vector<ann_epoch> history;  // one per epoch run
};

// `x`: one column of raw (unnormalised) ann_inputs per sample; `y`: 1 walking, 0 standing.
// The normalisation is the largest |value| per input in `train_x` (1 where it is 0).
// An empty validation set runs max_epochs without early stopping.
// REQUIRES: train_x.rows() == ann_input_count, columns match the labels, train_x not empty,
// val_x has ann_input_count rows (or is empty).
ann_training_result train_ann(const Eigen::MatrixXf& train_x, const Eigen::VectorXf& train_y,
                              const Eigen::MatrixXf& val_x, const Eigen::VectorXf& val_y,
                              const ann_training_options& options = {});

}  // namespace insoled::core
