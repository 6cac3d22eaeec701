#include "config/model_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "config/json_fields.hpp"
#include "config/summary_json.hpp"

namespace insoled::config {

namespace {

using nlohmann::json;
using namespace detail;

constexpr const char* format_name = "insoled-model";
// 10 s at 100 Hz: the bridge holds every decision back this long, so a file cannot ask for more.
constexpr std::size_t max_bridge_samples = 1000;
constexpr std::size_t max_learn_blocks = 86400;
// Bounds of the other fields, so that a file cannot ask for a window of 1e12 samples (memory) or
// a threshold no insole reaches: windows up to 10 s, forces up to what ten saturated sensors give
// (PROTOCOL.md section 4), COP speeds up to 100000 deg/s.
constexpr std::size_t max_window_n = 1000;
constexpr std::size_t max_stepping_hold_n = 6000;  // 1 minute
constexpr double max_threshold_n = 10 * 102350.0;
constexpr double max_cop_w_deg_s = 100000;

json factors_json(const core::factor_params& f) {
  json j = {{"window_n", f.window_n}, {"contact_n", f.contact_n}, {"lowpass_hz", f.lowpass_hz}};
  if (f.swing_zero_ratio > 0) j["swing_zero_ratio"] = f.swing_zero_ratio;  // absent: off
  return j;
}

// `w`: where the object is, for messages ("factors", "cop_w.factors").
core::factor_params factors_from(const json& f, const std::string& w) {
  core::factor_params p;
  p.window_n = count_in(field(f, w, "window_n"), path_of(w, "window_n"), 1, max_window_n);
  p.contact_n = number_in(field(f, w, "contact_n"), path_of(w, "contact_n"), 0, max_threshold_n);
  p.lowpass_hz = number(field(f, w, "lowpass_hz"), path_of(w, "lowpass_hz"));
  if (p.lowpass_hz < 0 || p.lowpass_hz >= 50)
    throw field_error(path_of(w, "lowpass_hz") + ": expected 0 (off) or a cut-off below fs/2 = 50 Hz");
  if (f.contains("swing_zero_ratio")) {
    p.swing_zero_ratio = number(f["swing_zero_ratio"], path_of(w, "swing_zero_ratio"));
    if (p.swing_zero_ratio < 0 || p.swing_zero_ratio >= 1)
      throw field_error(path_of(w, "swing_zero_ratio") + ": expected 0 (off) or a share below 1");
  }
  return p;
}

json filter_json(const core::post_filter_params& p) {
  return {{"hysteresis", p.hysteresis},
          {"min_duration_samples", p.min_duration_samples},
          {"bridge_samples", p.bridge_samples},
          {"bridge_confirm_samples", p.bridge_confirm_samples},
          {"stop_advance_samples", p.stop_advance_samples},
          {"step_veto_samples", p.step_veto_samples},
          {"step_gate_back_samples", p.step_gate_back_samples},
          {"step_gate_ahead_samples", p.step_gate_ahead_samples}};
}

core::post_filter_params filter_from(const json& j, const std::string& w) {
  core::post_filter_params p;
  p.hysteresis = number(field(j, w, "hysteresis"), path_of(w, "hysteresis"));
  if (p.hysteresis < 0 || p.hysteresis >= 0.5)
    throw field_error(path_of(w, "hysteresis") + ": expected a value in [0, 0.5)");
  p.min_duration_samples =
      count_in(field(j, w, "min_duration_samples"), path_of(w, "min_duration_samples"), 1, max_bridge_samples);
  // Absent in files written before the bridge existed: no bridge.
  const auto bridge_field = [&](const char* key) -> std::size_t {
    if (!j.contains(key)) return 0;
    const auto n = count(j[key], path_of(w, key));
    if (n > max_bridge_samples)
      throw field_error(path_of(w, key) + ": expected at most " + std::to_string(max_bridge_samples));
    return n;
  };
  p.bridge_samples = bridge_field("bridge_samples");
  p.bridge_confirm_samples = bridge_field("bridge_confirm_samples");
  // Absent in files written before the stop advance existed: none.
  p.stop_advance_samples = bridge_field("stop_advance_samples");
  // Absent in files written before the step veto existed: none. It holds a run back as long.
  p.step_veto_samples = bridge_field("step_veto_samples");
  // Absent in files written before the step gate existed: none.
  p.step_gate_back_samples = bridge_field("step_gate_back_samples");
  p.step_gate_ahead_samples = bridge_field("step_gate_ahead_samples");
  return p;
}

json ann_json(const core::ann_network& n) {
  json inputs = json::array();
  for (std::string_view name : core::ann_input_names) inputs.push_back(std::string(name));
  json w1 = json::array();
  for (Eigen::Index j = 0; j < n.w1.rows(); ++j) {
    json row = json::array();
    for (Eigen::Index i = 0; i < n.w1.cols(); ++i) row.push_back(n.w1(j, i));
    w1.push_back(row);
  }
  return {{"inputs", inputs},
          {"hidden_activation", "tanh"},
          {"output_activation", "logistic"},
          {"input_scale", std::vector<double>(n.input_scale.begin(), n.input_scale.end())},
          {"w1", w1},
          {"b1", std::vector<double>(n.b1.data(), n.b1.data() + n.b1.size())},
          {"w2", std::vector<double>(n.w2.data(), n.w2.data() + n.w2.size())},
          {"b2", n.b2}};
}

core::ann_network ann_from(const json& j, const std::string& w) {
  constexpr auto hidden = core::ann_hidden_count, inputs = core::ann_input_count;
  core::ann_network n;
  // The inputs by name, in order (ann_json writes them): a model of other inputs is not this one.
  const auto names = texts(field(j, w, "inputs"), path_of(w, "inputs"));
  json expected = json::array();
  for (std::string_view name : core::ann_input_names) expected.push_back(std::string(name));
  if (json(names) != expected)
    throw field_error(path_of(w, "inputs") + ": expected " + expected.dump() + ", got " + json(names).dump());
  if (text(field(j, w, "hidden_activation"), path_of(w, "hidden_activation")) != "tanh")
    throw field_error(path_of(w, "hidden_activation") + ": expected \"tanh\"");
  if (text(field(j, w, "output_activation"), path_of(w, "output_activation")) != "logistic")
    throw field_error(path_of(w, "output_activation") + ": expected \"logistic\"");
  const auto scale = numbers(field(j, w, "input_scale"), path_of(w, "input_scale"), inputs);
  for (std::size_t i = 0; i < inputs; ++i) {
    if (!(scale[i] > 0)) throw field_error(path_of(w, "input_scale") + "[" + std::to_string(i) + "]: expected > 0");
    n.input_scale[i] = scale[i];
  }
  const json& w1 = field(j, w, "w1");
  if (!w1.is_array() || w1.size() != hidden)
    throw field_error(path_of(w, "w1") + ": expected " + std::to_string(hidden) + " rows (hidden nodes) of " +
                      std::to_string(inputs) + " numbers, got " +
                      (w1.is_array() ? std::to_string(w1.size()) + " rows" : w1.type_name()));
  n.w1.resize(hidden, inputs);
  for (std::size_t r = 0; r < hidden; ++r) {
    const auto row = numbers(w1[r], path_of(w, "w1") + "[" + std::to_string(r) + "]", inputs);
    for (std::size_t i = 0; i < inputs; ++i) n.w1(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) = row[i];
  }
  const auto b1 = numbers(field(j, w, "b1"), path_of(w, "b1"), hidden);
  const auto w2 = numbers(field(j, w, "w2"), path_of(w, "w2"), hidden);
  n.b1 = Eigen::Map<const Eigen::VectorXd>(b1.data(), static_cast<Eigen::Index>(hidden));
  n.w2 = Eigen::Map<const Eigen::VectorXd>(w2.data(), static_cast<Eigen::Index>(hidden));
  n.b2 = number(field(j, w, "b2"), path_of(w, "b2"));
  return n;
}

// null when the model does not say (files from before the augmentation was recorded).
json augmentation_json(const std::optional<core::ann_augmentation_record>& a) {
  if (!a) return nullptr;
  return {{"grf_gain_spread", a->grf_gain_spread},
          {"sensor_gain_spread", a->forces.sensor_gain_spread},
          {"offset_max_n", a->forces.offset_max_n},
          {"dead_sensor_chance", a->forces.dead_sensor_chance},
          {"stuck_sensor_chance", a->forces.stuck_sensor_chance},
          {"noise_sd_n", a->forces.noise_sd_n},
          {"share", a->share},
          {"adds", a->adds}};
}

std::optional<core::ann_augmentation_record> augmentation_from(const json& j, const std::string& w) {
  if (!j.contains("ann_augmentation") || j["ann_augmentation"].is_null()) return std::nullopt;
  const std::string aw = path_of(w, "ann_augmentation");
  const json& a = j["ann_augmentation"];
  if (!a.is_object()) throw field_error(aw + ": expected an object, got " + a.type_name());
  core::ann_augmentation_record r;
  r.grf_gain_spread = number(field(a, aw, "grf_gain_spread"), path_of(aw, "grf_gain_spread"));
  r.forces.sensor_gain_spread = number(field(a, aw, "sensor_gain_spread"), path_of(aw, "sensor_gain_spread"));
  r.forces.offset_max_n = number(field(a, aw, "offset_max_n"), path_of(aw, "offset_max_n"));
  r.forces.dead_sensor_chance = number(field(a, aw, "dead_sensor_chance"), path_of(aw, "dead_sensor_chance"));
  if (a.contains("stuck_sensor_chance"))  // absent in files from before it existed: off
    r.forces.stuck_sensor_chance = number(a["stuck_sensor_chance"], path_of(aw, "stuck_sensor_chance"));
  r.forces.noise_sd_n = number(field(a, aw, "noise_sd_n"), path_of(aw, "noise_sd_n"));
  r.share = number(field(a, aw, "share"), path_of(aw, "share"));
  if (a.contains("adds")) {  // absent: the copies replaced their recordings
    const json& adds = a["adds"];
    if (!adds.is_boolean())
      throw field_error(path_of(aw, "adds") + ": expected true or false, got " + adds.type_name());
    r.adds = adds.get<bool>();
  }
  return r;
}

json provenance_json(const core::training_provenance& p) {
  json reports = json::array();
  for (const auto& r : p.reports) {
    json s = summary_json(r.result);
    s["data"] = r.data;
    s["method"] = r.method;
    s["filtered"] = r.filtered;
    reports.push_back(s);
  }
  return {
      {"data", p.data},
      {"seed", p.seed},
      {"test_fraction", p.test_fraction},
      {"date_utc", p.date_utc},
      {"ann_epochs", p.ann_epochs},
      {"ann_best_epoch", p.ann_best_epoch},
      {"ann_augmentation", augmentation_json(p.ann_augmentation)},
      {"split", {{"train", p.train_recordings}, {"validation", p.validation_recordings}, {"test", p.test_recordings}}},
      {"reports", reports}};
}

core::training_provenance provenance_from(const json& j, const std::string& w) {
  core::training_provenance p;
  p.data = texts(field(j, w, "data"), path_of(w, "data"));
  p.seed = count(field(j, w, "seed"), path_of(w, "seed"));
  p.test_fraction = number_in(field(j, w, "test_fraction"), path_of(w, "test_fraction"), 0, 0.9);
  p.date_utc = text(field(j, w, "date_utc"), path_of(w, "date_utc"));
  p.ann_epochs = count(field(j, w, "ann_epochs"), path_of(w, "ann_epochs"));
  p.ann_best_epoch = count(field(j, w, "ann_best_epoch"), path_of(w, "ann_best_epoch"));
  p.ann_augmentation = augmentation_from(j, w);
  const std::string sw = path_of(w, "split");
  const json& split = field(j, w, "split");
  p.train_recordings = texts(field(split, sw, "train"), path_of(sw, "train"));
  p.validation_recordings = texts(field(split, sw, "validation"), path_of(sw, "validation"));
  p.test_recordings = texts(field(split, sw, "test"), path_of(sw, "test"));
  const std::string rw = path_of(w, "reports");
  const json& reports = field(j, w, "reports");
  if (!reports.is_array()) throw field_error(rw + ": expected an array, got " + reports.type_name());
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const std::string iw = rw + "[" + std::to_string(i) + "]";
    core::model_report r;
    r.data = text(field(reports[i], iw, "data"), path_of(iw, "data"));
    r.method = text(field(reports[i], iw, "method"), path_of(iw, "method"));
    r.filtered = flag(field(reports[i], iw, "filtered"), path_of(iw, "filtered"));
    r.result = summary_from_json(reports[i], iw);
    p.reports.push_back(r);
  }
  return p;
}

core::model model_from(const json& j) {
  const json& format = field(j, "", "format");
  if (!format.is_string() || format.get<std::string>() != format_name)
    throw field_error("format: expected \"insoled-model\", this is not a model file");
  const auto version = count(field(j, "", "version"), "version");
  if (version != static_cast<std::uint64_t>(core::model_version))
    throw field_error("version: this is a version " + std::to_string(version) +
                      " model file; this build reads version " + std::to_string(core::model_version));
  core::model m;
  m.group = text(field(j, "", "group"), "group");
  // "mixed": what `insoled train` writes for recordings of both groups (e.g. a real folder of
  // controls and patients, cross-validated by scripts/compare-mlp.py).
  if (m.group != "healthy" && m.group != "patient" && m.group != "mixed")
    throw field_error("group: expected \"healthy\", \"patient\" or \"mixed\", got " + json(m.group).dump());
  m.factors = factors_from(field(j, "", "factors"), "factors");
  const json& o = field(j, "", "off_feet");
  m.off_feet.standing_load_n =
      number_in(field(o, "off_feet", "standing_load_n"), "off_feet.standing_load_n", 0, max_threshold_n);
  m.off_feet.fraction = number_in(field(o, "off_feet", "fraction"), "off_feet.fraction", 0, 1);
  // Added within version 1: files written before it decide per sample.
  m.off_feet.window_n = o.contains("window_n") ? count_in(o["window_n"], "off_feet.window_n", 1, max_window_n) : 1;
  // Added within version 1: files written before it keep the cohort's load.
  m.off_feet.learn_blocks = o.contains("learn_blocks") ? count(o["learn_blocks"], "off_feet.learn_blocks") : 0;
  if (m.off_feet.learn_blocks > max_learn_blocks)
    throw field_error("off_feet.learn_blocks: expected at most " + std::to_string(max_learn_blocks) +
                      " (a day of 1 s blocks)");
  // Added within version 1: files written before it decide from the mean load alone.
  m.off_feet.stepping_hold_n = o.contains("stepping_hold_n")
                                   ? count_in(o["stepping_hold_n"], "off_feet.stepping_hold_n", 0, max_stepping_hold_n)
                                   : 0;
  const json& t = field(j, "", "tam");
  m.tam.left_th_n = number_in(field(t, "tam", "left_th_n"), "tam.left_th_n", 0, max_threshold_n);
  m.tam.right_th_n = number_in(field(t, "tam", "right_th_n"), "tam.right_th_n", 0, max_threshold_n);
  const json& cw = field(j, "", "cop_w");
  m.cop_w_threshold_deg_s =
      number_in(field(cw, "cop_w", "threshold_deg_s"), "cop_w.threshold_deg_s", 0, max_cop_w_deg_s);
  // Added within version 1: files written before it read the model's factors.
  m.cop_w_factors = cw.contains("factors") ? factors_from(cw["factors"], "cop_w.factors") : m.factors;
  m.ann = ann_from(field(j, "", "ann"), "ann");
  const json& pf = field(j, "", "post_filters");
  m.tam_filter = filter_from(field(pf, "post_filters", "tam"), "post_filters.tam");
  m.cop_w_filter = filter_from(field(pf, "post_filters", "cop_w"), "post_filters.cop_w");
  m.ann_filter = filter_from(field(pf, "post_filters", "ann"), "post_filters.ann");
  m.provenance = provenance_from(field(j, "", "provenance"), "provenance");
  return m;
}

}  // namespace

std::string model_to_json(const core::model& m) {
  const json j = {{"format", format_name},
                  {"version", core::model_version},
                  {"group", m.group},
                  {"factors", factors_json(m.factors)},
                  {"off_feet",
                   {{"standing_load_n", m.off_feet.standing_load_n},
                    {"fraction", m.off_feet.fraction},
                    {"window_n", m.off_feet.window_n},
                    {"learn_blocks", m.off_feet.learn_blocks},
                    {"stepping_hold_n", m.off_feet.stepping_hold_n}}},
                  {"tam", {{"left_th_n", m.tam.left_th_n}, {"right_th_n", m.tam.right_th_n}}},
                  {"cop_w", {{"threshold_deg_s", m.cop_w_threshold_deg_s}, {"factors", factors_json(m.cop_w_factors)}}},
                  {"ann", ann_json(m.ann)},
                  {"post_filters",
                   {{"tam", filter_json(m.tam_filter)},
                    {"cop_w", filter_json(m.cop_w_filter)},
                    {"ann", filter_json(m.ann_filter)}}},
                  {"provenance", provenance_json(m.provenance)}};
  return j.dump(1) + "\n";
}

core::model parse_model(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 12: ...": keep the reason.
    // Not only parse_error: a number beyond a double is out_of_range.406 (found by fuzzing).
    std::string why = e.what();
    if (const auto at = why.find("] "); at != std::string::npos) why = why.substr(at + 2);
    throw model_file_error(name + ": not valid JSON: " + why);
  }
  try {
    return model_from(j);
  } catch (const field_error& e) {
    throw model_file_error(name + ": " + e.what());
  } catch (const json::exception& e) {
    throw model_file_error(name + ": " + e.what());
  }
}

core::model load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw model_file_error(path + ": cannot open the model file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw model_file_error(path + ": cannot read the model file");
  return parse_model(text.str(), path);
}

namespace {
std::string temporary_of(const std::string& path) { return path + ".tmp"; }
}  // namespace

void check_model_writable(const std::string& path) {
  const std::string tmp = temporary_of(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw model_file_error(path + ": cannot write the model file (" + std::strerror(errno) + ")");
  std::fclose(f);
  std::remove(tmp.c_str());
}

void save_model(const core::model& m, const std::string& path) {
  const std::string tmp = temporary_of(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw model_file_error(path + ": cannot write the model file");
    out << model_to_json(m);
    out.flush();
    if (!out) throw model_file_error(path + ": cannot write the model file");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw model_file_error(path + ": cannot write the model file");
  }
}

}  // namespace insoled::config
