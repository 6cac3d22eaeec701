// `insoled evaluate --model MODEL.json [--method tam|cop_w|ann|all] [--json] RECORDINGS...`: the
// figures of METHOD.md section 4 for each method of a model on labelled recordings.
#include <iostream>

#include "config/model_file.hpp"
#include "config/report_json.hpp"
#include "core/classify/make_classifier.hpp"
#include "core/classify/training.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/model_summary.hpp"
#include "server/cli/recording_inputs.hpp"
#include "server/cli/report_table.hpp"

namespace insoled::server::cli {

namespace {

struct evaluate_args {
  std::string model_path;
  std::string method = "all";
  bool json = false;
  bool unfiltered = false;
  std::string record;
  std::vector<std::string> inputs;
};

int run_evaluate(const evaluate_args& a) {
  auto m = config::load_model(a.model_path);
  const auto recs = read_recording_inputs(a.inputs);
  std::vector<config::method_result> rows;
  for (core::classifier_method method : core::all_methods) {
    const std::string name(core::method_name(method));
    if (a.method != "all" && a.method != name) continue;
    const bool filtered = !a.unfiltered && core::filter_of(m, method).enabled();
    rows.push_back({.method = name, .filtered = filtered, .result = core::evaluate_model(m, method, filtered, recs)});
  }
  if (a.json) {
    std::cout << config::evaluation_json(rows) << "\n";
  } else {
    print_model_summary(std::cout, m);
    print_report_table(std::cout, rows);
  }
  if (!a.record.empty()) {
    // Replace an earlier report of the same data, method and filter.
    auto& reports = m.provenance.reports;
    for (const auto& r : rows) {
      std::erase_if(reports, [&](const core::model_report& o) {
        return o.data == a.record && o.method == r.method && o.filtered == r.filtered;
      });
      reports.push_back({.data = a.record, .method = r.method, .filtered = r.filtered, .result = r.result});
    }
    config::save_model(m, a.model_path);
  }
  return exit_ok;
}

}  // namespace

void add_evaluate_command(CLI::App& app, command_registry& out) {
  auto args = std::make_shared<evaluate_args>();
  auto* sub = app.add_subcommand("evaluate", "Accuracy and delays of a model's methods on labelled recordings");
  sub->add_option("--model", args->model_path, "Model file (JSON)")->required();
  sub->add_option("--method", args->method, "tam, cop_w, ann or all (default all)")
      ->check(CLI::IsMember({"tam", "cop_w", "ann", "all"}));
  sub->add_flag("--json", args->json, "One JSON object instead of the table");
  sub->add_flag("--unfiltered", args->unfiltered, "The paper's methods without the model's post-filters");
  sub->add_option("--record", args->record, "Also store the figures in the model file under this data label");
  sub->add_option("recordings", args->inputs, "Labelled recordings: files or folders of .csv")->required();
  out.push_back({sub, [args] { return run_evaluate(*args); }});
}

}  // namespace insoled::server::cli
