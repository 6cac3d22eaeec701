#include "db/postgres/hub_records.hpp"

#include <array>
#include <cstdlib>
#include <map>
#include <string_view>

namespace insoled::db::pg {

namespace {

core::state state_of(std::int64_t code) {
  return code == 1 ? core::state::walking : code == 2 ? core::state::off_feet : core::state::standing;
}

std::int64_t code_of(core::state s) { return static_cast<std::int64_t>(s); }

// "{0.5,1.25,...}" (PostgreSQL's text form of a float8[]) into 24 numbers.
std::array<double, 24> hours_of(std::string_view text) {
  std::array<double, 24> h{};
  if (!text.empty() && text.front() == '{') text.remove_prefix(1);
  std::size_t i = 0;
  while (!text.empty() && i < 24) {
    const auto comma = text.find_first_of(",}");
    h[i++] = std::strtod(std::string(text.substr(0, comma)).c_str(), nullptr);
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  return h;
}

constexpr const char* episode_columns =
    "state, start_t_s, end_t_s, steps, classifier, mean_confidence, gap_s, faulty_sensors";

core::episode episode_at(const result& r, int i, int col0) {
  core::episode e;
  e.st = state_of(r.integer(i, col0));
  e.start_t_s = r.real(i, col0 + 1);
  e.end_t_s = r.real(i, col0 + 2);
  e.steps = static_cast<long>(r.integer(i, col0 + 3));
  e.classifier = std::string(r.text(i, col0 + 4));
  e.mean_confidence = r.real(i, col0 + 5);
  e.gap_s = r.real(i, col0 + 6);
  e.faulty_sensors = static_cast<std::uint16_t>(r.integer(i, col0 + 7) & ((1 << core::sensor_count) - 1));
  return e;
}

constexpr const char* summary_columns =
    "to_char(date, 'YYYY-MM-DD'), tz, coverage_s, valid, walking_s, standing_s, off_feet_s, walking_bouts, "
    "bouts_lt10s, bouts_10_30s, bouts_30_60s, bouts_ge60s, bout_median_s, bout_p90_s, bout_longest_s, steps, "
    "cadence_spm, sit_to_stand, walking_min_by_hour";

}  // namespace

void put_wearer(connection& c, const wearer_row& w) {
  c.run(
      "INSERT INTO wearers (id, name, group_name, tz, height_m, device, created_t_s) VALUES ($1,$2,$3,$4,$5,$6,$7) "
      "ON CONFLICT (id) DO UPDATE SET name = EXCLUDED.name, group_name = EXCLUDED.group_name, tz = EXCLUDED.tz, "
      "height_m = EXCLUDED.height_m, device = EXCLUDED.device",
      w.id, w.name, w.group, w.tz, w.height_m, w.device, w.created_t_s);
}

namespace {
wearer_row wearer_at(const result& r, int i) {
  return {std::string(r.text(i, 0)),
          std::string(r.text(i, 1)),
          std::string(r.text(i, 2)),
          std::string(r.text(i, 3)),
          r.real(i, 4),
          std::string(r.text(i, 5)),
          r.real(i, 6)};
}
}  // namespace

std::optional<wearer_row> get_wearer(connection& c, const std::string& id) {
  const auto r = c.run("SELECT id, name, group_name, tz, height_m, device, created_t_s FROM wearers WHERE id = $1", id);
  if (r.rows() == 0) return std::nullopt;
  return wearer_at(r, 0);
}

std::vector<wearer_row> all_wearers(connection& c) {
  const auto r = c.run("SELECT id, name, group_name, tz, height_m, device, created_t_s FROM wearers ORDER BY id");
  std::vector<wearer_row> out;
  for (int i = 0; i < r.rows(); ++i) out.push_back(wearer_at(r, i));
  return out;
}

void upsert_episodes(connection& c, const std::string& wearer_id, const std::vector<core::episode>& episodes) {
  if (episodes.empty()) return;
  std::map<double, const core::episode*> by_start;  // ON CONFLICT may touch a row once per statement
  for (const auto& e : episodes) by_start[e.start_t_s] = &e;
  std::vector<std::int64_t> state, steps, faulty;
  std::vector<double> start, end, conf, gap;
  std::vector<std::string> classifier;
  std::vector<bool> cut;
  for (const auto& [s, e] : by_start) {
    state.push_back(code_of(e->st));
    start.push_back(e->start_t_s);
    end.push_back(e->end_t_s);
    steps.push_back(e->steps);
    classifier.push_back(e->classifier);
    conf.push_back(e->mean_confidence);
    gap.push_back(e->gap_s);
    cut.push_back(e->cut_short);
    faulty.push_back(e->faulty_sensors);
  }
  c.run(
      "INSERT INTO episodes (wearer_id, state, start_t_s, end_t_s, steps, classifier, mean_confidence, gap_s, "
      "cut_short, faulty_sensors) "
      "SELECT $1, * FROM unnest($2::smallint[], $3::float8[], $4::float8[], $5::bigint[], $6::text[], $7::float8[], "
      "$8::float8[], $9::boolean[], $10::integer[]) "
      "ON CONFLICT (wearer_id, start_t_s) DO UPDATE SET state = EXCLUDED.state, end_t_s = EXCLUDED.end_t_s, "
      "steps = EXCLUDED.steps, classifier = EXCLUDED.classifier, mean_confidence = EXCLUDED.mean_confidence, "
      "gap_s = EXCLUDED.gap_s, cut_short = EXCLUDED.cut_short, faulty_sensors = EXCLUDED.faulty_sensors",
      wearer_id, array_literal(state), array_literal(start), array_literal(end), array_literal(steps),
      array_literal(classifier), array_literal(conf), array_literal(gap), array_literal(cut), array_literal(faulty));
  // An episode in progress that has closed since is listed closed only.
  c.run("DELETE FROM in_progress WHERE wearer_id = $1 AND start_t_s = ANY($2::float8[])", wearer_id,
        array_literal(start));
}

void upsert_gaps(connection& c, const std::string& wearer_id, const std::vector<core::gap>& gaps) {
  if (gaps.empty()) return;
  std::map<double, double> by_start;
  for (const auto& g : gaps) by_start[g.start_t_s] = g.end_t_s;
  std::vector<double> start, end;
  for (const auto& [s, e] : by_start) {
    start.push_back(s);
    end.push_back(e);
  }
  c.run(
      "INSERT INTO gaps (wearer_id, start_t_s, end_t_s) SELECT $1, * FROM unnest($2::float8[], $3::float8[]) "
      "ON CONFLICT (wearer_id, start_t_s) DO UPDATE SET end_t_s = EXCLUDED.end_t_s",
      wearer_id, array_literal(start), array_literal(end));
}

void upsert_summaries(connection& c, const std::string& wearer_id, const std::vector<core::daily_summary>& days) {
  if (days.empty()) return;
  std::map<std::string, const core::daily_summary*> by_date;
  for (const auto& d : days) by_date[d.date] = &d;
  std::vector<std::string> date, tz, hours;
  std::vector<double> coverage, walking, standing, off_feet, median, p90, longest, cadence;
  std::vector<bool> valid;
  std::vector<std::int64_t> bouts, lt10, b10_30, b30_60, ge60, steps, sts;
  for (const auto& [k, d] : by_date) {
    date.push_back(d->date);
    tz.push_back(d->tz);
    coverage.push_back(d->coverage_s);
    valid.push_back(d->valid);
    walking.push_back(d->walking_s);
    standing.push_back(d->standing_s);
    off_feet.push_back(d->off_feet_s);
    bouts.push_back(d->walking_bouts);
    lt10.push_back(d->bouts_lt10s);
    b10_30.push_back(d->bouts_10_30s);
    b30_60.push_back(d->bouts_30_60s);
    ge60.push_back(d->bouts_ge60s);
    median.push_back(d->bout_median_s);
    p90.push_back(d->bout_p90_s);
    longest.push_back(d->bout_longest_s);
    steps.push_back(d->steps);
    cadence.push_back(d->cadence_spm);
    sts.push_back(d->sit_to_stand);
    hours.push_back(array_literal(std::vector<double>(d->walking_min_by_hour.begin(), d->walking_min_by_hour.end())));
  }
  // The hours travel as text[] of float8[] literals (unnest cannot take a 2-D array row-wise).
  c.run(
      "INSERT INTO daily_summaries (wearer_id, date, tz, coverage_s, valid, walking_s, standing_s, off_feet_s, "
      "walking_bouts, bouts_lt10s, bouts_10_30s, bouts_30_60s, bouts_ge60s, bout_median_s, bout_p90_s, "
      "bout_longest_s, steps, cadence_spm, sit_to_stand, walking_min_by_hour) "
      "SELECT $1, d::date, tz, cov, v, w, s, o, b, b1, b2, b3, b4, med, p90, lng, st, cad, sts, h::float8[] FROM "
      "unnest($2::text[], $3::text[], $4::float8[], $5::boolean[], $6::float8[], $7::float8[], $8::float8[], "
      "$9::bigint[], $10::bigint[], $11::bigint[], $12::bigint[], $13::bigint[], $14::float8[], $15::float8[], "
      "$16::float8[], $17::bigint[], $18::float8[], $19::bigint[], $20::text[]) "
      "AS u(d, tz, cov, v, w, s, o, b, b1, b2, b3, b4, med, p90, lng, st, cad, sts, h) "
      "ON CONFLICT (wearer_id, date) DO UPDATE SET tz = EXCLUDED.tz, coverage_s = EXCLUDED.coverage_s, "
      "valid = EXCLUDED.valid, walking_s = EXCLUDED.walking_s, standing_s = EXCLUDED.standing_s, "
      "off_feet_s = EXCLUDED.off_feet_s, walking_bouts = EXCLUDED.walking_bouts, "
      "bouts_lt10s = EXCLUDED.bouts_lt10s, bouts_10_30s = EXCLUDED.bouts_10_30s, "
      "bouts_30_60s = EXCLUDED.bouts_30_60s, bouts_ge60s = EXCLUDED.bouts_ge60s, "
      "bout_median_s = EXCLUDED.bout_median_s, bout_p90_s = EXCLUDED.bout_p90_s, "
      "bout_longest_s = EXCLUDED.bout_longest_s, steps = EXCLUDED.steps, cadence_spm = EXCLUDED.cadence_spm, "
      "sit_to_stand = EXCLUDED.sit_to_stand, walking_min_by_hour = EXCLUDED.walking_min_by_hour",
      wearer_id, array_literal(date), array_literal(tz), array_literal(coverage), array_literal(valid),
      array_literal(walking), array_literal(standing), array_literal(off_feet), array_literal(bouts),
      array_literal(lt10), array_literal(b10_30), array_literal(b30_60), array_literal(ge60), array_literal(median),
      array_literal(p90), array_literal(longest), array_literal(steps), array_literal(cadence), array_literal(sts),
      array_literal(hours));
}

void put_in_progress(connection& c, const std::string& wearer_id, const std::optional<core::episode>& open) {
  if (!open) {
    c.run("DELETE FROM in_progress WHERE wearer_id = $1", wearer_id);
    return;
  }
  const auto& e = *open;
  // Not when that episode is already stored closed (a late status after its end).
  c.run(
      "INSERT INTO in_progress (wearer_id, state, start_t_s, end_t_s, steps, classifier, mean_confidence, gap_s, "
      "faulty_sensors) "
      "SELECT $1::text, $2::smallint, $3::float8, $4::float8, $5::bigint, $6::text, $7::float8, $8::float8, "
      "$9::integer WHERE NOT "
      "EXISTS (SELECT 1 FROM episodes WHERE wearer_id = $1 AND "
      "start_t_s = $3::float8) ON CONFLICT (wearer_id) DO UPDATE SET state = EXCLUDED.state, "
      "start_t_s = EXCLUDED.start_t_s, end_t_s = EXCLUDED.end_t_s, steps = EXCLUDED.steps, "
      "classifier = EXCLUDED.classifier, mean_confidence = EXCLUDED.mean_confidence, gap_s = EXCLUDED.gap_s, "
      "faulty_sensors = EXCLUDED.faulty_sensors",
      wearer_id, code_of(e.st), e.start_t_s, e.end_t_s, static_cast<std::int64_t>(e.steps), e.classifier,
      e.mean_confidence, e.gap_s, std::int64_t{e.faulty_sensors});
}

void put_status(connection& c, const status_row& s) {
  // A status older than the one stored (a retried batch) does not replace it.
  c.run(
      "INSERT INTO wearer_status (wearer_id, received_t_s, sent_t_s, link, state, last_sample_t_s, status) "
      "VALUES ($1,$2,$3,$4,$5,$6,$7::jsonb) ON CONFLICT (wearer_id) DO UPDATE SET received_t_s = "
      "EXCLUDED.received_t_s, "
      "sent_t_s = EXCLUDED.sent_t_s, link = EXCLUDED.link, state = EXCLUDED.state, "
      "last_sample_t_s = EXCLUDED.last_sample_t_s, status = EXCLUDED.status "
      "WHERE wearer_status.sent_t_s <= EXCLUDED.sent_t_s",
      s.wearer_id, s.received_t_s, s.sent_t_s, s.link, s.state, s.last_sample_t_s, s.status_json);
}

std::vector<core::episode> get_episodes(connection& c, const std::string& wearer_id, const episode_range& q) {
  const auto r =
      c.run(std::string("SELECT ") + episode_columns +
                ", cut_short FROM episodes WHERE wearer_id = $1 AND "
                "start_t_s < $2 AND end_t_s > $3 AND ($4::smallint IS NULL OR state = $4) AND "
                "($5::float8 IS NULL OR start_t_s < $5) ORDER BY start_t_s DESC LIMIT $6",
            wearer_id, q.to_t_s, q.from_t_s, q.state ? std::optional<std::int64_t>(code_of(*q.state)) : std::nullopt,
            q.before_start_t_s, static_cast<std::int64_t>(q.limit));
  std::vector<core::episode> out;
  out.reserve(static_cast<std::size_t>(r.rows()));
  for (int i = 0; i < r.rows(); ++i) {
    out.push_back(episode_at(r, i, 0));
    out.back().cut_short = r.boolean(i, 8);
  }
  return out;
}

std::vector<core::gap> get_gaps(connection& c, const std::string& wearer_id, double from_t_s, double to_t_s) {
  const auto r = c.run(
      "SELECT start_t_s, end_t_s FROM gaps WHERE wearer_id = $1 AND start_t_s < $2 AND end_t_s > $3 "
      "ORDER BY start_t_s",
      wearer_id, to_t_s, from_t_s);
  std::vector<core::gap> out;
  for (int i = 0; i < r.rows(); ++i) out.push_back({r.real(i, 0), r.real(i, 1)});
  return out;
}

std::vector<core::daily_summary> get_summaries(connection& c, const std::string& wearer_id, core::civil_date first,
                                               core::civil_date last) {
  const auto r = c.run(std::string("SELECT ") + summary_columns +
                           " FROM daily_summaries WHERE wearer_id = $1 AND date >= $2::date AND date <= $3::date "
                           "ORDER BY date",
                       wearer_id, core::to_string(first), core::to_string(last));
  std::vector<core::daily_summary> out;
  for (int i = 0; i < r.rows(); ++i) {
    core::daily_summary d;
    d.date = std::string(r.text(i, 0));
    d.tz = std::string(r.text(i, 1));
    d.coverage_s = r.real(i, 2);
    d.valid = r.boolean(i, 3);
    d.walking_s = r.real(i, 4);
    d.standing_s = r.real(i, 5);
    d.off_feet_s = r.real(i, 6);
    d.walking_bouts = static_cast<long>(r.integer(i, 7));
    d.bouts_lt10s = static_cast<long>(r.integer(i, 8));
    d.bouts_10_30s = static_cast<long>(r.integer(i, 9));
    d.bouts_30_60s = static_cast<long>(r.integer(i, 10));
    d.bouts_ge60s = static_cast<long>(r.integer(i, 11));
    d.bout_median_s = r.real(i, 12);
    d.bout_p90_s = r.real(i, 13);
    d.bout_longest_s = r.real(i, 14);
    d.steps = static_cast<long>(r.integer(i, 15));
    d.cadence_spm = r.real(i, 16);
    d.sit_to_stand = static_cast<long>(r.integer(i, 17));
    d.walking_min_by_hour = hours_of(r.text(i, 18));
    out.push_back(std::move(d));
  }
  return out;
}

std::optional<core::episode> get_in_progress(connection& c, const std::string& wearer_id) {
  const auto r = c.run(std::string("SELECT ") + episode_columns + " FROM in_progress WHERE wearer_id = $1", wearer_id);
  if (r.rows() == 0) return std::nullopt;
  return episode_at(r, 0, 0);
}

std::optional<status_row> get_status(connection& c, const std::string& wearer_id) {
  const auto r = c.run(
      "SELECT received_t_s, sent_t_s, link, state, last_sample_t_s, status::text FROM wearer_status "
      "WHERE wearer_id = $1",
      wearer_id);
  if (r.rows() == 0) return std::nullopt;
  status_row s;
  s.wearer_id = wearer_id;
  s.received_t_s = r.real(0, 0);
  s.sent_t_s = r.real(0, 1);
  s.link = std::string(r.text(0, 2));
  if (!r.is_null(0, 3)) s.state = std::string(r.text(0, 3));
  s.last_sample_t_s = r.real_or_null(0, 4);
  s.status_json = std::string(r.text(0, 5));
  return s;
}

record_counts count_record(connection& c, const std::string& wearer_id) {
  const auto r = c.run(
      "SELECT (SELECT count(*) FROM episodes WHERE wearer_id = $1), "
      "(SELECT count(*) FROM gaps WHERE wearer_id = $1), "
      "(SELECT count(*) FROM daily_summaries WHERE wearer_id = $1)",
      wearer_id);
  return {r.integer(0, 0), r.integer(0, 1), r.integer(0, 2)};
}

}  // namespace insoled::db::pg
