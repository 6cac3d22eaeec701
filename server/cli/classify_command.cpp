// `insoled classify --model MODEL.json [--method tam|cop_w|ann] [--unfiltered] REC.csv`: the state
// the daemon's pipeline gives every sample of a recording (off feet, the method, the model's
// post-filter), as CSV on stdout: `t_s,state,reference` with 0 standing, 1 walking, 2 off feet,
// and the recording's own label (empty where it has none), for plotting and outside tools.
#include <iostream>

#include "config/model_file.hpp"
#include "core/base/text_buffer.hpp"
#include "core/classify/make_classifier.hpp"
#include "core/recording/recording_reader.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/method_option.hpp"

namespace insoled::server::cli {

namespace {

struct classify_args {
  std::string model_path;
  core::classifier_method method = core::classifier_method::ann;
  bool unfiltered = false;
  std::string path;
};

int run_classify(const classify_args& a) {
  const auto m = config::load_model(a.model_path);
  const auto rec = core::read_recording(a.path);
  if (!rec.header.height_m)
    throw std::runtime_error(a.path + ": no height_m in the header; the factors need the sensor geometry");
  const bool filtered = !a.unfiltered && core::filter_of(m, a.method).enabled();
  const auto states = core::classify_recording(m, a.method, filtered, rec);
  core::text_buffer out(std::cout, std::size_t{1} << 18);
  out.put("t_s,state,reference\n");
  for (std::size_t i = 0; i < states.size(); ++i) {
    out.put_number(rec.samples[i].t_s);
    out.put(',');
    out.put(static_cast<char>('0' + static_cast<int>(states[i])));
    out.put(',');
    if (const auto ref = rec.samples[i].reference) out.put(static_cast<char>('0' + static_cast<int>(*ref)));
    out.put('\n');
  }
  out.flush();
  return std::cout ? exit_ok : exit_failure;
}

}  // namespace

void add_classify_command(CLI::App& app, command_registry& out) {
  auto args = std::make_shared<classify_args>();
  auto* sub = app.add_subcommand("classify", "The state of every sample of a recording by a model's method, as CSV");
  sub->add_option("--model", args->model_path, "Model file (JSON)")->required();
  add_method_option(*sub, args->method, "The method (default ann)");
  sub->add_flag("--unfiltered", args->unfiltered, "The paper's method without the model's post-filter");
  sub->add_option("recording", args->path, "Recording (PROTOCOL.md section 5)")->required()->check(CLI::ExistingFile);
  out.push_back({sub, [args] { return run_classify(*args); }});
}

}  // namespace insoled::server::cli
