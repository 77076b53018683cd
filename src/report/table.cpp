#include "report/table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

#include "injury/assess.hpp"
#include "injury/result_reader.hpp"

namespace legsim::report {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kAngles[3] = {"ankle_dorsiflexion", "ankle_eversion",
                                    "ankle_internal_rotation"};
// The loading phase ends where the force has fallen to this fraction of its peak.
constexpr double kLoadingEndFraction = 0.1;

double num(const json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>()
                                                                : RunFigures::kNone;
}

const json& member(const json& j, const char* key) {
  static const json none;
  return j.is_object() && j.contains(key) ? j[key] : none;
}

// The end of the loading phase in the history of a force: the first sample after the peak below
// kLoadingEndFraction of it, or the last sample.
double loading_end(const std::vector<double>& t, const std::vector<double>& f) {
  if (t.empty()) return RunFigures::kNone;
  const size_t k = static_cast<size_t>(std::max_element(f.begin(), f.end()) - f.begin());
  for (size_t i = k; i < f.size(); ++i)
    if (f[i] < kLoadingEndFraction * f[k]) return t[i];
  return t.back();
}

double peak_abs(const std::vector<double>& t, const std::vector<double>& v, double until) {
  double p = RunFigures::kNone;
  for (size_t i = 0; i < v.size(); ++i) {
    if (t[i] > until) break;
    p = std::isnan(p) ? std::abs(v[i]) : std::max(p, std::abs(v[i]));
  }
  return p;
}

std::string fixed(double v, int digits, const char* suffix = "") {
  return std::isnan(v) ? std::string("-") : fmt::format("{:.{}f}{}", v, digits, suffix);
}

std::string grouped(int64_t n) {
  std::string s = std::to_string(n), out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i > 0 && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string angles(const std::array<double, 3>& a) {
  return fmt::format("{} / {} / {}", fixed(a[0], 2), fixed(a[1], 2), fixed(a[2], 2));
}

// Summary components of failed discrete elements: "discrete.lig_LP.failure_time".
constexpr std::string_view kFailureSuffix = ".failure_time";

// Ligament and muscle names as the discrete component reports them.
std::string element_name(const std::string& key) {
  std::string n = key.substr(0, key.size() - kFailureSuffix.size());
  if (n.rfind("discrete.", 0) == 0) n = n.substr(9);
  if (n.rfind("lig_", 0) == 0) n = n.substr(4);
  return n;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + '"';
}

std::string csv_num(double v) {
  return std::isnan(v) ? std::string() : fmt::format("{}", v);
}

}  // namespace

std::string run_name(const std::string& dir) {
  const std::string n = fs::path(dir).filename().string();
  return n.empty() ? fs::path(dir).parent_path().filename().string() : n;
}

RunFigures run_figures(const std::string& dir, const std::string& channel) {
  RunFigures r;
  r.name = run_name(dir);
  r.channel = channel;
  const json s = injury::read_json_file((fs::path(dir) / "summary.json").string());
  const json& model = member(s, "model");
  if (model.is_object()) {
    r.size = model.value("size", "");
    r.level = model.value("level", -1);
  }
  r.status = s.value("status", "");
  r.cycles = s.value("cycles", int64_t{0});
  r.end_time = num(s, "end_time");
  r.wall_time = num(s, "wall_time_s");
  r.threads = s.value("threads", 0);
  const json& e = member(s, "energy");
  r.energy_ratio = num(e, "energy_ratio");
  const double internal = num(e, "internal"), hourglass = num(e, "hourglass");
  if (internal > 0) r.hourglass_ratio = hourglass / internal;
  r.max_added_mass_ratio = num(member(s, "added_mass"), "max_part_ratio");

  const json& ch = member(member(s, "channels"), channel.c_str());
  r.raw_peak = num(ch, "max");
  r.peak = r.raw_peak;
  r.peak_time = num(ch, "t_max");
  if (ch.is_object() && ch.contains("filtered")) {
    r.cfc = ch.value("cfc", 0);
    r.peak = num(ch["filtered"], "max");
    r.peak_time = num(ch["filtered"], "t_max");
  }

  for (const auto& [key, value] : member(s, "components").items())
    if (key.size() > kFailureSuffix.size() && key.ends_with(kFailureSuffix) && value.is_number())
      r.failures.emplace_back(element_name(key), value.get<double>());
  std::stable_sort(r.failures.begin(), r.failures.end(),
                   [](const auto& a, const auto& b) { return a.second < b.second; });

  const json& inj = member(s, "injury");
  if (inj.is_object() && inj.contains("local_assessment") && inj["local_assessment"].is_boolean())
    r.fractures_assessed = inj["local_assessment"].get<bool>();
  else if (inj.is_object())  // summaries before the flag: assessed if anything local is there
    r.fractures_assessed =
        inj.contains("first_fracture") ||
        (inj.contains("regions") && inj["regions"].is_array() && !inj["regions"].empty());
  const json& ff = member(inj, "first_fracture");
  if (ff.is_object()) {
    r.first_fracture_bone = ff.value("bone", "");
    r.first_fracture_region = ff.value("region", "");
    r.first_fracture_time = num(ff, "time");
    r.first_fracture_force = num(ff, "tibia_compression");
  }

  const fs::path raw_csv = fs::path(dir) / "channels.csv";
  const fs::path filtered_csv = fs::path(dir) / "channels_filtered.csv";
  if (!fs::exists(raw_csv)) return r;
  const injury::ChannelTable raw = injury::read_channel_csv(raw_csv.string());
  // The loading phase from the filtered force where there is one: raw contact spikes would end
  // or extend it by a sample.
  const injury::ChannelTable filtered = fs::exists(filtered_csv)
                                            ? injury::read_channel_csv(filtered_csv.string())
                                            : injury::ChannelTable{};
  const injury::ChannelTable& ft = filtered.find(channel) ? filtered : raw;
  if (const injury::Channel* f = ft.find(channel)) r.loading_end = loading_end(ft.time, f->values);
  for (int a = 0; a < 3; ++a) {
    const injury::Channel* c = raw.find(kAngles[a]);
    if (!c) continue;
    r.angles_whole[a] = peak_abs(raw.time, c->values, raw.time.empty() ? 0.0 : raw.time.back());
    if (!std::isnan(r.loading_end))
      // Samples of the two files need not coincide: a relative margin keeps the end's own sample.
      r.angles_loading[a] = peak_abs(raw.time, c->values, r.loading_end * (1 + 1e-9));
  }
  return r;
}

std::string figures_markdown(const std::vector<RunFigures>& runs) {
  const std::string ch = runs.empty() ? std::string("tibia_Fz") : runs.front().channel;
  std::string out = fmt::format(
      "| run | size | level | status | cycles | wall | threads | energy ratio | hourglass / "
      "internal | max added mass | peak {} | raw | failed | first fracture | angles, loading "
      "phase | angles, whole record |\n",
      ch);
  out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RunFigures& r : runs) {
    const std::string peak = std::isnan(r.peak)
                                 ? "-"
                                 : fmt::format("{:.0f} N at {:.1f} ms{}", r.peak, 1e3 * r.peak_time,
                                               r.cfc > 0 ? fmt::format(", CFC {}", r.cfc) : "");
    const std::string fracture =
        !r.fractures_assessed ? "not assessed (no fields)"
        : r.first_fracture_bone.empty()
            ? "none"
            : fmt::format("{} {}, {:.1f} ms{}", r.first_fracture_bone, r.first_fracture_region,
                          1e3 * r.first_fracture_time,
                          std::isnan(r.first_fracture_force)
                              ? ""
                              : fmt::format(", {:.0f} N", r.first_fracture_force));
    const std::string loading =
        std::isnan(r.loading_end)
            ? "-"
            : fmt::format("{} rad (to {:.1f} ms)", angles(r.angles_loading), 1e3 * r.loading_end);
    out += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        r.name, r.size.empty() ? "-" : r.size, r.level < 0 ? "-" : std::to_string(r.level),
        r.status, grouped(r.cycles), fixed(r.wall_time, 0, " s"), r.threads,
        fixed(r.energy_ratio, 4), fixed(100 * r.hourglass_ratio, 1, " %"),
        fixed(100 * r.max_added_mass_ratio, 1, " %"), peak, fixed(r.raw_peak, 0, " N"),
        r.failures.size(), fracture, loading,
        std::isnan(r.angles_whole[0]) && std::isnan(r.angles_whole[1])
            ? std::string("-")
            : angles(r.angles_whole) + " rad");
  }
  std::string failed;
  for (const RunFigures& r : runs) {
    if (r.failures.empty()) continue;
    failed += "- " + r.name + ":";
    for (size_t i = 0; i < r.failures.size(); ++i)
      failed += fmt::format("{} {} {:.1f} ms", i == 0 ? "" : ",", r.failures[i].first,
                            1e3 * r.failures[i].second);
    failed += "\n";
  }
  if (!failed.empty()) out += "\nFailed discrete elements (time of failure):\n\n" + failed;
  return out;
}

std::string figures_csv(const std::vector<RunFigures>& runs) {
  std::string out =
      "run,size,level,status,cycles,end_time_s,wall_time_s,threads,energy_ratio,hourglass_ratio,"
      "max_added_mass_ratio,channel,cfc,peak,peak_time_s,raw_peak,failed,failures,"
      "first_fracture_bone,first_fracture_region,first_fracture_time_s,first_fracture_force_N,"
      "loading_end_s,dorsiflexion_loading_rad,eversion_loading_rad,internal_rotation_loading_rad,"
      "dorsiflexion_max_rad,eversion_max_rad,internal_rotation_max_rad\n";
  for (const RunFigures& r : runs) {
    std::string failures;
    for (const auto& [n, t] : r.failures) {
      if (!failures.empty()) failures += ';';
      failures += fmt::format("{}@{}", n, t);
    }
    std::vector<std::string> f{csv_field(r.name),
                               csv_field(r.size),
                               r.level < 0 ? "" : std::to_string(r.level),
                               csv_field(r.status),
                               std::to_string(r.cycles),
                               csv_num(r.end_time),
                               csv_num(r.wall_time),
                               std::to_string(r.threads),
                               csv_num(r.energy_ratio),
                               csv_num(r.hourglass_ratio),
                               csv_num(r.max_added_mass_ratio),
                               csv_field(r.channel),
                               std::to_string(r.cfc),
                               csv_num(r.peak),
                               csv_num(r.peak_time),
                               csv_num(r.raw_peak),
                               std::to_string(r.failures.size()),
                               csv_field(failures),
                               csv_field(r.first_fracture_bone),
                               csv_field(r.first_fracture_region),
                               csv_num(r.first_fracture_time),
                               csv_num(r.first_fracture_force),
                               csv_num(r.loading_end)};
    for (double a : r.angles_loading) f.push_back(csv_num(a));
    for (double a : r.angles_whole) f.push_back(csv_num(a));
    for (size_t i = 0; i < f.size(); ++i) {
      if (i > 0) out += ',';
      out += f[i];
    }
    out += "\n";
  }
  return out;
}

}  // namespace legsim::report
