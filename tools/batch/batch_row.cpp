#include "tools/batch/batch_row.hpp"

#include <algorithm>
#include <climits>
#include <charconv>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tools/batch/batch.hpp"

namespace pitch {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;

// Errors name the place: FILE:LINE: key 'K': what.
struct Where {
  const std::string& path;
  int line;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ResultFileError(fmt::format("{}:{}: key '{}': {}", path, line, key, what));
  }
  [[noreturn]] void fail_line(const std::string& what) const {
    throw ResultFileError(fmt::format("{}:{}: {}", path, line, what));
  }
};

const json& need(const json& j, const char* key, const Where& w) {
  const auto it = j.find(key);
  if (it == j.end()) w.fail(key, "missing");
  return *it;
}

std::string get_string(const json& j, const char* key, const Where& w) {
  const json& v = need(j, key, w);
  if (!v.is_string()) w.fail(key, "expected a string, found " + v.dump());
  return v.get<std::string>();
}

long long get_integer(const json& j, const char* key, const Where& w, long long lo, long long hi) {
  const json& v = need(j, key, w);
  if (!v.is_number_integer()) w.fail(key, "expected an integer, found " + v.dump());
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))
    w.fail(key, "out of range: " + v.dump());
  const long long x = v.get<long long>();
  if (x < lo || x > hi) w.fail(key, "out of range: " + v.dump());
  return x;
}

std::uint64_t get_u64(const json& j, const char* key, const Where& w) {
  const json& v = need(j, key, w);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
    w.fail(key, "expected a non-negative integer, found " + v.dump());
  return v.get<std::uint64_t>();
}

double get_number(const json& j, const char* key, const Where& w) {
  const json& v = need(j, key, w);
  if (!v.is_number()) w.fail(key, "expected a number, found " + v.dump());
  return v.get<double>();
}

bool get_bool(const json& j, const char* key, const Where& w) {
  const json& v = need(j, key, w);
  if (!v.is_boolean()) w.fail(key, "expected true or false, found " + v.dump());
  return v.get<bool>();
}

std::array<long long, 2> get_int_pair(const json& j, const char* key, const Where& w) {
  const json& v = need(j, key, w);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer() ||
      v[0].get<long long>() < 0 || v[1].get<long long>() < 0)
    w.fail(key, "expected [left, right] non-negative integers, found " + v.dump());
  return {v[0].get<long long>(), v[1].get<long long>()};
}

std::array<int, 2> get_count_pair(const json& j, const char* key, const Where& w) {
  const auto p = get_int_pair(j, key, w);
  if (p[0] > 1000000000LL || p[1] > 1000000000LL) w.fail(key, "out of range: " + need(j, key, w).dump());
  return {static_cast<int>(p[0]), static_cast<int>(p[1])};
}

void check_pair_of_numbers(const json& j, const char* key, const Where& w) {
  const json& v = need(j, key, w);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    w.fail(key, "expected [left, right] numbers, found " + v.dump());
}

RunInfo parse_header(const json& j, const Where& w) {
  if (!j.is_object()) w.fail_line("the first line is not a JSON object (expected the run header)");
  if (j.find("pitch_batch") == j.end())
    w.fail("pitch_batch", "missing: the first line must be the run header of a pitch batch results file");
  const long long version = get_integer(j, "pitch_batch", w, 0, 1000000);
  if (version != kFormatVersion)
    w.fail("pitch_batch", fmt::format("format version {} (this pitch reads {})", version, kFormatVersion));
  RunInfo run;
  run.team_a = get_string(j, "team_a", w);
  run.team_b = get_string(j, "team_b", w);
  run.seed = get_u64(j, "seed", w);
  run.matches = static_cast<int>(get_integer(j, "matches", w, 1, kMaxMatches));
  const json& ov = need(j, "overrides", w);
  if (!ov.is_array()) w.fail("overrides", "expected an array of strings, found " + ov.dump());
  for (const json& o : ov) {
    if (!o.is_string()) w.fail("overrides", "expected an array of strings, found " + ov.dump());
    run.overrides.push_back(o.get<std::string>());
  }
  const std::string shard = get_string(j, "shard", w);
  try {
    run.shard = parse_shard(shard);
  } catch (const std::invalid_argument& e) {
    w.fail("shard", e.what());
  }
  return run;
}

// "decision_ms": two objects {"n", "sum", "max", "hist": {bucket: count}}; the counts must add up.
std::array<agents::DecisionHistogram, 2> get_decisions(const json& j, const Where& w) {
  const json& d = j["decision_ms"];
  auto bad = [&](const std::string& why) { w.fail("decision_ms", why + ", found " + d.dump().substr(0, 200)); };
  if (!d.is_array() || d.size() != 2) bad("expected an array of two objects");
  std::array<agents::DecisionHistogram, 2> out;
  for (std::size_t side = 0; side < 2; ++side) {
    const json& o = d[side];
    if (!o.is_object() || !o.contains("n") || !o.contains("sum") || !o.contains("max") || !o.contains("hist"))
      bad("each side needs n, sum, max and hist");
    agents::DecisionHistogram& h = out[side];
    if (!o["n"].is_number_integer() || o["n"].get<long long>() < 0) bad("n must be a count");
    if (!o["sum"].is_number() || !o["max"].is_number() || o["sum"].get<double>() < 0 || o["max"].get<double>() < 0)
      bad("sum and max must be non-negative numbers");
    h.count = o["n"].get<long long>();
    h.sum_ms = o["sum"].get<double>();
    h.max_ms = o["max"].get<double>();
    if (!o["hist"].is_object()) bad("hist must be an object");
    std::int64_t total = 0;
    for (const auto& [key, value] : o["hist"].items()) {
      int k = -1;
      try {
        std::size_t used = 0;
        k = std::stoi(key, &used);
        if (used != key.size()) k = -1;
      } catch (const std::exception&) {
        k = -1;
      }
      if (k < 0 || k >= agents::DecisionHistogram::kBuckets) bad("hist bucket '" + key + "' out of range");
      if (!value.is_number_integer() || value.get<long long>() < 0) bad("hist counts must be counts");
      h.counts[static_cast<std::size_t>(k)] = value.get<long long>();
      total += value.get<long long>();
    }
    if (total != h.count) bad("hist counts add up to " + std::to_string(total) + ", not n");
  }
  return out;
}

MatchRow parse_row(const json& j, const Where& w, const RunInfo& run) {
  if (!j.is_object()) w.fail_line("not a JSON object");
  MatchRow r;
  r.index = static_cast<int>(get_integer(j, "index", w, 0, run.matches - 1));
  r.seed = get_u64(j, "seed", w);
  // The seed follows from the run seed and the index: a row of another run (or a header
  // over another run's rows) would count in the wrong statistics.
  if (const std::uint64_t expect = match_seed(run.seed, r.index); r.seed != expect)
    w.fail("seed", fmt::format("{} is not the seed of match {} of the header's run (seed {}: expected {}); "
                               "the row belongs to another run",
                               r.seed, r.index, run.seed, expect));
  r.teams = {get_string(j, "left", w), get_string(j, "right", w)};
  const std::string a_side = get_string(j, "a_side", w);
  if (a_side != "left" && a_side != "right") w.fail("a_side", "expected \"left\" or \"right\", found \"" + a_side + "\"");
  r.a_left = a_side == "left";
  r.score = get_count_pair(j, "score", w);
  r.penalty_score = get_count_pair(j, "penalty_score", w);
  r.penalties = get_bool(j, "penalties", w);
  auto per_side = [&](const char* key, int TeamStats::*field) {
    const auto p = get_count_pair(j, key, w);
    r.stats.team[0].*field = p[0];
    r.stats.team[1].*field = p[1];
  };
  per_side("shots", &TeamStats::shots);
  per_side("passes", &TeamStats::passes);
  per_side("offsides", &TeamStats::offsides);
  per_side("fouls", &TeamStats::fouls);
  per_side("yellow_cards", &TeamStats::yellow_cards);
  per_side("red_cards", &TeamStats::red_cards);
  per_side("corner_kicks", &TeamStats::corner_kicks);
  per_side("free_kicks", &TeamStats::free_kicks);
  check_pair_of_numbers(j, "possession", w);
  const auto pc = get_int_pair(j, "possession_cycles", w);
  r.stats.team[0].possession_cycles = pc[0];
  r.stats.team[1].possession_cycles = pc[1];
  r.stats.play_on_cycles = get_integer(j, "play_on_cycles", w, 0, 1LL << 50);
  // Keys added after the first format: absent in older rows (read as 0), checked when present.
  auto optional_pair = [&](const char* key, std::array<int, 2>& out) {
    if (j.find(key) != j.end()) out = get_count_pair(j, key, w);
  };
  optional_pair("pass_attempts", r.pass_attempts);
  optional_pair("back_pass_catches", r.checks.back_pass_catches);
  optional_pair("catch_faults", r.checks.catch_faults);
  optional_pair("free_kick_faults", r.checks.free_kick_faults);
  if (j.find("stuck_spells") != j.end()) r.checks.stuck_spells = static_cast<int>(get_integer(j, "stuck_spells", w, 0, 1000000000));
  if (j.find("set_play_timeouts") != j.end())
    r.checks.set_play_timeouts = static_cast<int>(get_integer(j, "set_play_timeouts", w, 0, 1000000000));
  if (j.find("lowest_stamina") != j.end()) {
    check_pair_of_numbers(j, "lowest_stamina", w);
    const json& v = j["lowest_stamina"];
    r.checks.lowest_stamina = {v[0].get<double>(), v[1].get<double>()};
  }
  r.stats.team[0].goals = r.score[0];
  r.stats.team[1].goals = r.score[1];
  r.cycles = static_cast<int>(get_integer(j, "cycles", w, 0, 1000000000));
  r.wall_s = get_number(j, "wall_s", w);
  r.cpu_s = get_number(j, "cpu_s", w);
  if (j.find("decision_ms") != j.end()) r.decisions = get_decisions(j, w);
  if (j.find("log") != j.end()) r.log = get_string(j, "log", w);
  // The sides follow from the run and the index: odd indices put team B on the left.
  const bool expect_a_left = r.index % 2 == 0;
  if (r.a_left != expect_a_left)
    w.fail("a_side", fmt::format("index {} must have team A on the {}", r.index, expect_a_left ? "left" : "right"));
  const std::string& expect_left = expect_a_left ? run.team_a : run.team_b;
  const std::string& expect_right = expect_a_left ? run.team_b : run.team_a;
  if (r.teams[0] != expect_left) w.fail("left", "'" + r.teams[0] + "' but the header's run puts '" + expect_left + "' there");
  if (r.teams[1] != expect_right)
    w.fail("right", "'" + r.teams[1] + "' but the header's run puts '" + expect_right + "' there");
  return r;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto number = [&](const std::string& part, int& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return !part.empty() && ec == std::errc() && end == part.data() + part.size();
  };
  Shard s;
  if (slash == std::string::npos || !number(text.substr(0, slash), s.number) ||
      !number(text.substr(slash + 1), s.count))
    throw std::invalid_argument("'" + text + "' is not K/N (e.g. 2/8)");
  if (s.count < 1 || s.number < 1 || s.number > s.count)
    throw std::invalid_argument("'" + text + "': need 1 <= K <= N");
  return s;
}

std::string run_difference(const RunInfo& a, const RunInfo& b) {
  if (a.team_a != b.team_a) return "team_a";
  if (a.team_b != b.team_b) return "team_b";
  if (a.seed != b.seed) return "seed";
  if (a.matches != b.matches) return "matches";
  if (a.overrides != b.overrides) return "overrides";
  return "";
}

bool MatchRow::same_match(const MatchRow& o) const {
  return index == o.index && seed == o.seed && teams == o.teams && a_left == o.a_left && score == o.score &&
         penalty_score == o.penalty_score && penalties == o.penalties && stats == o.stats &&
         pass_attempts == o.pass_attempts && checks == o.checks && cycles == o.cycles && log == o.log;
}

std::string header_line(const RunInfo& run) {
  ojson j;
  j["pitch_batch"] = kFormatVersion;
  j["team_a"] = run.team_a;
  j["team_b"] = run.team_b;
  j["seed"] = run.seed;
  j["matches"] = run.matches;
  j["overrides"] = run.overrides;
  j["shard"] = run.shard.text();
  return j.dump();
}

std::string row_line(const MatchRow& r) {
  ojson j;
  j["index"] = r.index;
  j["seed"] = r.seed;
  j["left"] = r.teams[0];
  j["right"] = r.teams[1];
  j["a_side"] = r.a_left ? "left" : "right";
  j["score"] = r.score;
  j["penalty_score"] = r.penalty_score;
  j["penalties"] = r.penalties;
  auto pair = [&](int TeamStats::*field) {
    return std::array<int, 2>{r.stats.team[0].*field, r.stats.team[1].*field};
  };
  j["shots"] = pair(&TeamStats::shots);
  j["possession"] = std::array<double, 2>{r.stats.possession_share(0), r.stats.possession_share(1)};
  j["possession_cycles"] = std::array<long, 2>{r.stats.team[0].possession_cycles, r.stats.team[1].possession_cycles};
  j["passes"] = pair(&TeamStats::passes);
  j["offsides"] = pair(&TeamStats::offsides);
  j["fouls"] = pair(&TeamStats::fouls);
  j["yellow_cards"] = pair(&TeamStats::yellow_cards);
  j["red_cards"] = pair(&TeamStats::red_cards);
  j["corner_kicks"] = pair(&TeamStats::corner_kicks);
  j["free_kicks"] = pair(&TeamStats::free_kicks);
  j["play_on_cycles"] = r.stats.play_on_cycles;
  j["pass_attempts"] = r.pass_attempts;
  j["stuck_spells"] = r.checks.stuck_spells;
  j["set_play_timeouts"] = r.checks.set_play_timeouts;
  j["back_pass_catches"] = r.checks.back_pass_catches;
  j["catch_faults"] = r.checks.catch_faults;
  j["free_kick_faults"] = r.checks.free_kick_faults;
  j["lowest_stamina"] = r.checks.lowest_stamina;
  j["cycles"] = r.cycles;
  j["wall_s"] = r.wall_s;
  j["cpu_s"] = r.cpu_s;
  if (r.decisions[0].count > 0 || r.decisions[1].count > 0) {
    json d = json::array();
    for (const agents::DecisionHistogram& h : r.decisions) {
      json hist = json::object();
      for (int k = 0; k < agents::DecisionHistogram::kBuckets; ++k)
        if (h.counts[static_cast<std::size_t>(k)] > 0) hist[std::to_string(k)] = h.counts[static_cast<std::size_t>(k)];
      d.push_back({{"n", h.count}, {"sum", h.sum_ms}, {"max", h.max_ms}, {"hist", hist}});
    }
    j["decision_ms"] = d;
  }
  if (!r.log.empty()) j["log"] = r.log;
  return j.dump();
}

ResultsFile read_results(const std::string& path, bool allow_truncated_tail) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ResultFileError(path + ": cannot open");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_results(buf.str(), path, allow_truncated_tail);
}

ResultsFile parse_results(const std::string& text, const std::string& path, bool allow_truncated_tail) {
  ResultsFile file;
  std::unordered_map<int, int> line_of_index;
  std::size_t pos = 0;
  int line_no = 0;
  bool have_header = false;
  while (pos < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', pos);
    const Where w{path, line_no};
    if (nl == std::string::npos) {
      // A hard kill can cut the last write short: its line has no newline.
      if (!allow_truncated_tail)
        w.fail_line("the last line is incomplete (no newline: the run was killed while writing it); "
                    "`pitch batch --resume` drops it and replays that match");
      file.truncated_tail = true;
      break;
    }
    const std::string line = text.substr(pos, nl - pos);
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {  // parse_error, and out_of_range for a number like 1e400
      w.fail_line(std::string("bad JSON: ") + e.what());
    }
    if (!have_header) {
      file.run = parse_header(j, w);
      have_header = true;
    } else {
      MatchRow row = parse_row(j, w, file.run);
      if (!file.run.shard.contains(row.index))
        w.fail("index", fmt::format("{} is not in shard {}", row.index, file.run.shard.text()));
      const auto [it, fresh] = line_of_index.emplace(row.index, line_no);
      if (!fresh) w.fail("index", fmt::format("duplicate index {} (first on line {})", row.index, it->second));
      file.rows.push_back(std::move(row));
      file.row_lines.push_back(line_no);
    }
    pos = nl + 1;
    file.complete_bytes = pos;
  }
  if (!have_header && file.truncated_tail) {
    file.has_header = false;  // killed while writing the header: nothing of the run is there
    return file;
  }
  if (!have_header) throw ResultFileError(path + ":1: empty file (expected the run header line)");
  return file;
}

MergedResults merge_results(const std::vector<std::string>& paths) {
  if (paths.empty()) throw ResultFileError("no results files given");
  MergedResults merged;
  std::unordered_map<int, std::string> where_of_index;  // index -> FILE:LINE
  for (std::size_t f = 0; f < paths.size(); ++f) {
    const ResultsFile file = read_results(paths[f], /*allow_truncated_tail=*/false);
    if (f == 0) {
      merged.run = file.run;
      merged.run.shard = Shard{};
    } else {
      const std::string diff = run_difference(merged.run, file.run);
      if (!diff.empty())
        throw ResultFileError(fmt::format("{}:1: key '{}': another run than {} (header {} vs {})", paths[f], diff,
                                          paths[0], header_line(file.run), header_line(merged.run)));
    }
    for (std::size_t k = 0; k < file.rows.size(); ++k) {
      const std::string here = fmt::format("{}:{}", paths[f], file.row_lines[k]);
      const auto [it, fresh] = where_of_index.emplace(file.rows[k].index, here);
      if (!fresh)
        throw ResultFileError(fmt::format("{}: key 'index': duplicate index {} (also at {})", here,
                                          file.rows[k].index, it->second));
      merged.rows.push_back(file.rows[k]);
    }
  }
  std::sort(merged.rows.begin(), merged.rows.end(),
            [](const MatchRow& a, const MatchRow& b) { return a.index < b.index; });
  const int missing = merged.run.matches - static_cast<int>(merged.rows.size());
  if (missing > 0) {
    std::string first;
    int listed = 0;
    std::size_t k = 0;
    for (int i = 0; i < merged.run.matches && listed < 10; ++i) {
      if (k < merged.rows.size() && merged.rows[k].index == i) {
        ++k;
        continue;
      }
      first += (listed++ ? ", " : "") + std::to_string(i);
    }
    merged.warnings.push_back(fmt::format("{} of the run's {} matches are in none of the files (indices {}{}); "
                                          "the summary covers the {} present",
                                          missing, merged.run.matches, first, missing > 10 ? ", ..." : "",
                                          merged.rows.size()));
  }
  return merged;
}

std::string csv_header() {
  std::string h = "index,seed,left,right,a_side,score_l,score_r,penalty_score_l,penalty_score_r,penalties";
  for (const char* k : {"shots", "possession", "passes", "offsides", "fouls", "yellow_cards", "red_cards",
                        "corner_kicks", "free_kicks"})
    h += fmt::format(",{0}_l,{0}_r", k);
  return h + ",play_on_cycles,cycles,wall_s,cpu_s,log";
}

std::string csv_row(const MatchRow& r) {
  std::string s = fmt::format("{},{},{},{},{},{},{},{},{},{}", r.index, r.seed, csv_field(r.teams[0]),
                              csv_field(r.teams[1]), r.a_left ? "left" : "right", r.score[0], r.score[1],
                              r.penalty_score[0], r.penalty_score[1], r.penalties ? "true" : "false");
  const auto& t = r.stats.team;
  s += fmt::format(",{},{}", t[0].shots, t[1].shots);
  s += fmt::format(",{},{}", r.stats.possession_share(0), r.stats.possession_share(1));
  for (int TeamStats::*f : {&TeamStats::passes, &TeamStats::offsides, &TeamStats::fouls, &TeamStats::yellow_cards,
                            &TeamStats::red_cards, &TeamStats::corner_kicks, &TeamStats::free_kicks})
    s += fmt::format(",{},{}", t[0].*f, t[1].*f);
  s += fmt::format(",{},{},{},{},{}", r.stats.play_on_cycles, r.cycles, r.wall_s, r.cpu_s, csv_field(r.log));
  return s;
}

}  // namespace pitch
