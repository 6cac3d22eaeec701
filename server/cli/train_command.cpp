// `insoled train --out MODEL.json [OPTIONS] RECORDINGS...` (options: `insoled train --help`): fits
// TAM, the COP_W threshold and the ANN on labelled recordings split by recording, saves the model,
// prints the test report.
#include <iomanip>
#include <iostream>
#include <optional>

#include "config/model_file.hpp"
#include "core/classify/training.hpp"
#include "server/base/utc_text.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_summary.hpp"
#include "server/cli/option_help.hpp"
#include "server/cli/recording_inputs.hpp"
#include "server/cli/report_table.hpp"

namespace insoled::server::cli {

namespace {

struct train_args {
  std::string out;
  std::vector<std::string> inputs;
  core::training_options opt;
  std::optional<double> cop_w_lowpass_hz;  // unset: the COP_W threshold reads opt.factors
  bool no_class_balance = false;           // --no-class-balance: opt.ann.balance_classes off
  bool constant_rate = false;              // --ann-constant-rate: opt.ann.halve_learning_rate off
  std::string stop_on = "loss";            // --ann-stop-on (a string: CLI11's enum mapping words its refusal badly)
  bool history = false;                    // --ann-history: print each epoch
  bool paper_scaling = false;              // --ann-paper-scaling: opt.ann.standardise off
  bool keep_light = false;                 // --ann-keep-light-samples
};

int run_train(train_args& a) {
  config::check_model_writable(a.out);  // before minutes of training, not after
  if (a.no_class_balance) a.opt.ann.balance_classes = false;
  if (a.constant_rate) a.opt.ann.halve_learning_rate = false;
  if (a.paper_scaling) a.opt.ann.standardise = false;
  if (a.keep_light) a.opt.ann_leaves_out_light_samples = false;
  a.opt.ann.stop = a.stop_on == "accuracy" ? core::ann_training_options::stop_on::accuracy
                                           : core::ann_training_options::stop_on::loss;
  const auto& aug = a.opt.ann_force_augmentation;
  if (aug.dead_sensor_chance + aug.stuck_sensor_chance > 1)
    throw std::runtime_error(
        "--aug-dead-sensor-chance and --aug-stuck-sensor-chance add up to more than 1 (a foot "
        "gets at most one fault)");
  const auto recs = read_recording_inputs(a.inputs);
  std::size_t standing = 0, walking = 0;
  for (const auto& r : recs)
    for (const auto& s : r.samples) {
      standing += s.reference == core::state::standing;
      walking += s.reference == core::state::walking;
    }
  if (standing == 0 || walking == 0)
    throw std::runtime_error("the recordings need samples labelled standing (0) and walking (1)");
  // With --test-fraction 0 (cross-validation, the test set held out by the caller) two will do.
  if (a.opt.test_fraction > 0 && recs.size() < 3)
    throw std::runtime_error("need at least 3 recordings to split into train, validation and test");
  if (recs.size() < 2) throw std::runtime_error("need at least 2 recordings to split into train and validation");
  if (a.cop_w_lowpass_hz) {
    a.opt.cop_w_factors = a.opt.factors;
    a.opt.cop_w_factors->lowpass_hz = *a.cop_w_lowpass_hz;
  }
  a.opt.date_utc = utc_now();
  a.opt.data = a.inputs;
  core::ann_training_result trained;
  const auto m = core::train_model(recs, a.opt, &trained);
  config::save_model(m, a.out);
  if (a.history) {
    std::cout << "epoch  rate      train loss  validation loss  validation accuracy\n";
    for (std::size_t e = 0; e < trained.history.size(); ++e) {
      const auto& h = trained.history[e];
      std::cout << std::setw(5) << e + 1 << "  " << std::setw(8) << std::setprecision(3) << h.learning_rate << "  "
                << std::fixed << std::setprecision(6) << std::setw(10) << h.train_loss << "  " << std::setw(15)
                << h.validation_loss << "  " << std::setprecision(4) << std::setw(17) << 100 * h.validation_accuracy
                << " %" << (e + 1 == trained.best_epoch ? "  best" : "") << "\n"
                << std::defaultfloat;
    }
  }

  const auto& p = m.provenance;
  std::cout << "trained on " << recs.size() << " recordings: " << p.train_recordings.size() << " train, "
            << p.validation_recordings.size() << " validation, " << p.test_recordings.size() << " test (seed " << p.seed
            << "); ANN " << p.ann_epochs << " epochs, best " << p.ann_best_epoch << "\n";
  print_model_summary(std::cout, m);
  std::vector<config::method_result> rows;
  for (const auto& r : p.reports) rows.push_back({r.method, r.filtered, r.result});
  if (!rows.empty()) {
    std::cout << "\n" << p.reports.front().data << ":\n";
    print_report_table(std::cout, rows);
  }
  std::cout << "model written to " << a.out << "\n";
  return exit_ok;
}

}  // namespace

void add_train_command(CLI::App& app, command_registry& out) {
  auto args = std::make_shared<train_args>();
  auto* sub = app.add_subcommand("train", "Fit TAM, the COP_W threshold and the ANN on labelled recordings");
  sub->add_option("--out", args->out, "Model file to write (JSON); checked before training")->required();
  sub->add_option("--seed", args->opt.seed,
                  "Seed of the split and of the ANN (default " + std::to_string(args->opt.seed) + ")");
  add_ranged(sub, "--test-fraction", args->opt.test_fraction, "Share of recordings held out for the test", 0.0, 0.9);
  add_ranged(sub, "--window", args->opt.factors.window_n, "COP_W window N in samples", 1, 1000);
  add_ranged(sub, "--contact-n", args->opt.factors.contact_n, "Contact threshold of a foot in N", 0.0, 1000.0);
  add_ranged(sub, "--swing-zero-ratio", args->opt.factors.swing_zero_ratio,
             "Learn each sensor's preload from the swings of walking (a foot below this share of the other's load) "
             "and take it off its readings; 0 = off",
             0.0, 0.9);
  add_ranged(sub, "--lowpass-hz", args->opt.factors.lowpass_hz, "Cut-off of the causal COP low-pass; 0 = off", 0.0,
             49.0);
  sub->add_option("--cop-w-lowpass-hz", args->cop_w_lowpass_hz,
                  "The COP_W threshold's own COP low-pass cut-off; 0 = off (0..49, default: --lowpass-hz)")
      ->check(CLI::Range(0.0, 49.0).description(""));
  add_ranged(sub, "--off-feet-fraction", args->opt.off_feet_fraction,
             "Off feet when the mean load over 1 s is below this share of the standing load", 0.0, 1.0);
  add_ranged(sub, "--off-feet-learn-blocks", args->opt.off_feet_learn_blocks,
             "Off feet judged against the wearer's load, learnt from the last N on-feet seconds; 0 = the training "
             "cohort's load",
             0, 86400);
  add_ranged(sub, "--off-feet-stepping-hold-n", args->opt.off_feet_stepping_hold_n,
             "Off feet only after this many samples without a step, a foot loading up after it was unloaded "
             "(300 = 3 s); 0 = the mean load alone",
             0, 6000);
  add_ranged(sub, "--grf-gain-spread", args->opt.grf_gain_spread,
             "ANN augmentation: GRF gain per training recording in [1/(1+s), 1+s]; 0 = off", 0.0, 4.0);
  auto& aug = args->opt.ann_force_augmentation;
  add_ranged(sub, "--aug-share", args->opt.ann_force_augmentation_share,
             "ANN augmentation at the force level: share of training recordings replaced by a copy as another "
             "insole would measure it, with the --aug-* perturbations below",
             0.0, 1.0);
  sub->add_flag("--aug-add", args->opt.ann_force_augmentation_adds,
                "... the copies are added beside the recordings they come from rather than replacing them");
  add_ranged(sub, "--aug-sensor-gain-spread", aug.sensor_gain_spread,
             "... each sensor's force times a gain in [1/(1+s), 1+s]; 0 = off", 0.0, 4.0);
  add_ranged(sub, "--aug-offset-n", aug.offset_max_n, "... each sensor's force plus a preload in [0, F] N; 0 = off",
             0.0, 100.0);
  add_ranged(sub, "--aug-dead-sensor-chance", aug.dead_sensor_chance,
             "... per foot, the chance that one sensor reads 0; 0 = off", 0.0, 1.0);
  add_ranged(sub, "--aug-stuck-sensor-chance", aug.stuck_sensor_chance,
             "... per foot, the chance that one sensor holds a level in [0, 2] x its peak instead (a foot gets at "
             "most one fault; with --aug-dead-sensor-chance at most 1); 0 = off",
             0.0, 1.0);
  add_ranged(sub, "--aug-noise-n", aug.noise_sd_n, "... Gaussian noise of this SD in N on loaded sensors; 0 = off", 0.0,
             100.0);
  add_ranged(sub, "--transition-guard-s", args->opt.transition_guard_s,
             "ANN training leaves out samples this close to a reference transition; 0 = off", 0.0, 5.0);
  add_ranged(sub, "--bridge-s", args->opt.bridge_s,
             "Post-filter bridge of every method: shorter runs between two of the other state take their state; "
             "0 = off",
             0.0, 10.0);
  add_ranged(sub, "--bridge-confirm-s", args->opt.bridge_confirm_s, "... where the state around then holds this long",
             0.0, 10.0);
  add_ranged(sub, "--step-veto-s", args->opt.step_veto_s,
             "Post-filter step veto of every method: a standing run at most this long between two walks, with a "
             "step of the off-feet rule in it, is walking from the step on; 0 = off",
             0.0, 10.0);
  add_ranged(sub, "--step-gate-s", args->opt.step_gate_s,
             "Post-filter step gate of every method: walking with no step of the off-feet rule within this long "
             "before it (or --step-gate-ahead-s after it) is standing; 0 with --step-gate-ahead-s 0 = off",
             0.0, 10.0);
  add_ranged(sub, "--step-gate-ahead-s", args->opt.step_gate_ahead_s, "... or within this long after it", 0.0, 10.0);
  sub->add_flag("--no-class-balance", args->no_class_balance,
                "ANN: weight each sample alike in the loss (by default each class weighs alike: N / (2 N_c) per "
                "sample of class c)");
  add_ranged(sub, "--max-epochs", args->opt.ann.max_epochs, "Most ANN epochs", 1, 10000);
  add_ranged(sub, "--ann-patience", args->opt.ann.patience,
             "ANN: stop after this many epochs without a better validation score", 1, 10000);
  add_ranged(sub, "--ann-batch-size", args->opt.ann.batch_size, "ANN: samples per mini-batch", 1, 1 << 20);
  add_ranged(sub, "--ann-learning-rate", args->opt.ann.learning_rate, "ANN: Adam step size", 1e-6, 1.0);
  sub->add_flag("--ann-constant-rate", args->constant_rate,
                "ANN: keep the step size (by default it is halved after each epoch without a better validation "
                "score)");
  sub->add_flag("--ann-paper-scaling", args->paper_scaling,
                "ANN: train on the inputs divided by their largest |value|, as stored (by default training runs on "
                "standardised inputs, mean 0 and SD 1, folded into that network at the end)");
  add_ranged(sub, "--ann-l2", args->opt.ann.l2, "ANN: L2 penalty 0.5 * l2 * |W|^2 on the weights; 0 = off", 0.0, 1.0);
  sub->add_option("--ann-stop-on", args->stop_on,
                  "ANN: the validation score early stopping keeps the best of: loss (weighted cross-entropy) or "
                  "accuracy (mean of the per-state accuracies) (default loss)")
      ->check(CLI::IsMember({"loss", "accuracy"}));
  sub->add_flag("--ann-keep-light-samples", args->keep_light,
                "ANN: train on every labelled sample (by default those whose GRF is below the off-feet threshold "
                "are left out)");
  sub->add_flag("--ann-history", args->history,
                "Print each ANN epoch: step size, training loss, validation loss and accuracy");
  sub->footer(
      "The model's group is the recordings' `# group:` line (healthy or patient), \"mixed\" when they differ; "
      "the daemon picks its default model by the wearer's group. The split: docs/classifiers.md.");
  sub->add_option("recordings", args->inputs, "Labelled recordings: files or folders of .csv")->required();
  out.push_back({sub, [args] { return run_train(*args); }});
}

}  // namespace insoled::server::cli
