// `insoled factors REC.csv [--window N] [--contact-n F] [--lowpass HZ] | [--model MODEL.json]`: the
// factors of METHOD.md section 1 for every sample of a recording, as CSV on stdout; with --model,
// exactly those the model's ANN and TAM read (its window, contact threshold, low-pass and swing
// zero: model::factors), for outside tools that compare against the model (scripts/compare-mlp.py).
#include <iostream>
#include <stdexcept>

#include "config/model_file.hpp"
#include "core/base/text_buffer.hpp"
#include "core/signal/factors.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/recording_stream.hpp"

namespace insoled::server::cli {

namespace {

struct factors_options {
  std::string path;
  core::factor_params params;
  std::string model_path;  // non-empty: params = that model's factors
};

void write_row(core::text_buffer& out, double t_s, const core::factor_values& v) {
  const double values[] = {t_s,        v.grf_n,    v.cop_x_m,          v.cop_y_m,       v.cop_lx_m,   v.cop_rx_m,
                           v.cop_ly_m, v.cop_ry_m, v.cop_gradient_deg, v.cop_dot_deg_s, v.cop_w_deg_s};
  bool first = true;
  for (const double x : values) {
    if (!first) out.put(',');
    first = false;
    out.put_number(x);
  }
  out.put('\n');
}

int run_factors(const factors_options& o) {
  const core::factor_params params = o.model_path.empty() ? o.params : config::load_model(o.model_path).factors;
  recording_stream rec(o.path, "the factors need");
  const auto& h = rec.header();
  if (params.lowpass_hz >= h.fs_hz / 2)
    throw std::runtime_error("the low-pass must be below half the sampling rate of " + o.path + " (" +
                             core::shortest_decimal(h.fs_hz / 2) + " Hz)");

  core::factor_stream stream(core::make_sensor_geometry(rec.height_m()), h.fs_hz, params);
  core::text_buffer out(std::cout, std::size_t{1} << 18);
  out.put("t_s,GRF,COP_X,COP_Y,COP_LX,COP_RX,COP_LY,COP_RY,COP_gradient,COP_dot,COP_W\n");
  core::recorded_sample s;
  bool gap = false;
  while (rec.next(s, gap)) write_row(out, s.t_s, stream.push(s.force_n, gap));  // on a bad row,
  out.flush();  // the buffer's destructor hands on the rows before it, then the error is printed
  return std::cout ? exit_ok : exit_failure;
}

}  // namespace

void add_factors_command(CLI::App& app, command_registry& out) {
  auto o = std::make_shared<factors_options>();
  auto* sub =
      app.add_subcommand("factors", "Print the factors of METHOD.md section 1 for every sample of a recording, as CSV");
  sub->add_option("recording", o->path, "Recording (PROTOCOL.md section 5)")->required()->check(CLI::ExistingFile);
  auto* model = sub->add_option("--model", o->model_path,
                                "The factors this model's ANN and TAM read (window, contact threshold, low-pass, "
                                "swing zero), instead of the options below")
                    ->check(CLI::ExistingFile);
  sub->add_option("--window", o->params.window_n, "COP_W window in samples")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}))
      ->excludes(model);
  sub->add_option("--contact-n", o->params.contact_n, "Force sum below which a foot has no COP, N")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6))
      ->excludes(model);
  sub->add_option("--lowpass", o->params.lowpass_hz,
                  "Causal low-pass of the COPs before COP_gradient, cut-off in Hz (off by default)")
      ->check(CLI::PositiveNumber)
      ->excludes(model);
  out.push_back({sub, [o] { return run_factors(*o); }});
}

}  // namespace insoled::server::cli
