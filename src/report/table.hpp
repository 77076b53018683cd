#pragma once
// The figures a validation table gives per run (docs/validation.md), read from result folders:
// status and cost, the acceptance checks, the peak of a force channel and the ankle angles over
// the loading phase. For parameter and population studies as much as for the validation pages.
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace legsim::report {

struct RunFigures {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::string name;    // the folder's name
  std::string size;    // occupant size of a generated leg ("" otherwise)
  int level = -1;      // mesh level of a generated leg (-1 otherwise)
  std::string status;  // ok, failed, interrupted, running
  int64_t cycles = 0;
  double end_time = kNone, wall_time = kNone;
  int threads = 0;
  double energy_ratio = kNone;
  double hourglass_ratio = kNone;       // hourglass / internal energy at the end
  double max_added_mass_ratio = kNone;  // largest part's added / physical mass
  // The force channel: peak of its filtered history where it has a CFC class, and of the raw one.
  std::string channel;
  int cfc = 0;  // 0: no class, the filtered figures are the raw ones
  double peak = kNone, peak_time = kNone, raw_peak = kNone;
  // Discrete elements that failed, with their failure time (s), in time order.
  std::vector<std::pair<std::string, double>> failures;
  // First element past its limit (injury.first_fracture), "" when none. Without field states
  // (--no-fields) the elements are not assessed: "none" would claim what was not looked at.
  bool fractures_assessed = true;
  std::string first_fracture_bone, first_fracture_region;
  double first_fracture_time = kNone, first_fracture_force = kNone;
  // Loading phase: from the start to the time the (filtered) channel falls below a tenth of its
  // peak after it, or the end of the record. Peak |angle| of ankle dorsiflexion, eversion and
  // internal rotation (rad) over that phase and over the whole record.
  double loading_end = kNone;
  std::array<double, 3> angles_loading{kNone, kNone, kNone}, angles_whole{kNone, kNone, kNone};
};

// A result folder's name for tables and reports: its last path component ("a/b/" gives "b").
std::string run_name(const std::string& dir);

// Reads DIR's summary.json, channels.csv and channels_filtered.csv (when present). A missing
// summary.json or a malformed file raises InputError naming it.
RunFigures run_figures(const std::string& dir, const std::string& channel = "tibia_Fz");

// A Markdown table with the failures listed under it, or CSV (SI units, full precision).
std::string figures_markdown(const std::vector<RunFigures>& runs);
std::string figures_csv(const std::vector<RunFigures>& runs);

}  // namespace legsim::report
