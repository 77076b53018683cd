// `legsim table`: the validation figures of result folders (docs/validation.md's tables). The
// expected values are worked out here from the synthetic histories, not by the reader's code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "report/report_command.hpp"
#include "report/table.hpp"
#include "result_fixture.hpp"

namespace fs = std::filesystem;
using legsim::report::RunFigures;

namespace {

constexpr double kDt = 5e-5;

// The first sample at or after time t on the kDt grid.
double next_sample(double t) {
  return std::ceil(t / kDt - 1e-9) * kDt;
}

// Where a half sine from t0 to t1 has fallen back below a tenth of its peak.
double tenth_after_peak(double t0, double t1) {
  return t0 + (t1 - t0) * (1.0 - std::asin(0.1) / std::numbers::pi);
}

fixture::Run table_run() {
  fixture::Run run;
  auto& ch = run.channels;
  ch.names = {{"tibia_Fz", "N"}, {"ankle_dorsiflexion", "rad"}, {"ankle_eversion", "rad"}};
  ch.values.resize(3);
  for (int i = 0; i <= 400; ++i) {
    const double t = i * kDt;
    ch.time.push_back(t);
    ch.values[0].push_back(fixture::half_sine(t, 0.002, 0.018, 5000));
    ch.values[1].push_back(20.0 * t);   // rises to 0.4 rad
    ch.values[2].push_back(-10.0 * t);  // to -0.2 rad: the peak is of |angle|
  }
  run.extra_summary = {
      {"model", {{"size", "female05"}, {"side", "right"}, {"level", 1}}},
      {"wall_time_s", 12.4},
      {"energy", {{"energy_ratio", 1.0002}, {"internal", 100.0}, {"hourglass", 4.0}}},
      {"added_mass", {{"max_part_ratio", 0.003}}},
      {"channels",
       {{"tibia_Fz",
         {{"unit", "N"},
          {"max", 5000.0},
          {"t_max", 0.010},
          {"cfc", 600},
          {"filtered", {{"max", 4000.0}, {"t_max", 0.007}}}}}}},
      {"components",
       {{"discrete.lig_PF.failure_time", 0.015},
        {"discrete.lig_LP.failure_time", 0.012},
        {"discrete.failed", 2},
        {"contact1_peak_force_N", 3.0}}},
      {"injury",
       {{"first_fracture",
         {{"bone", "talus"},
          {"region", "body"},
          {"time", 0.008},
          {"tibia_compression", 3500.0}}}}}};
  return run;
}

// A filtered force that peaks and falls earlier than the raw one (header as the solver writes).
void write_filtered(const std::string& dir) {
  std::ofstream f(fs::path(dir) / "channels_filtered.csv");
  f << "\"time [s]\",\"tibia_Fz [N] CFC600\"\n";
  f.precision(17);
  for (int i = 0; i <= 400; ++i)
    f << i * kDt << "," << fixture::half_sine(i * kDt, 0.002, 0.012, 4000) << "\n";
}

size_t fields(const std::string& line) {
  return 1 + static_cast<size_t>(std::count(line.begin(), line.end(), ','));
}

}  // namespace

TEST(Table, FiguresOfARunFromItsSummaryAndHistories) {
  const std::string dir = fixture::temp_dir("table_one") + "/uva-run";
  fixture::write_run(dir, table_run());
  RunFigures r = legsim::report::run_figures(dir);
  EXPECT_EQ(r.name, "uva-run");
  EXPECT_EQ(r.size, "female05");
  EXPECT_EQ(r.level, 1);
  EXPECT_EQ(r.status, "ok");
  EXPECT_EQ(r.cycles, 1000);
  EXPECT_DOUBLE_EQ(r.hourglass_ratio, 0.04);
  EXPECT_DOUBLE_EQ(r.max_added_mass_ratio, 0.003);
  EXPECT_EQ(r.cfc, 600);
  EXPECT_DOUBLE_EQ(r.peak, 4000.0);
  EXPECT_DOUBLE_EQ(r.raw_peak, 5000.0);
  // Failures in time order, the "discrete." and "lig_" prefixes off; other components ignored.
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_EQ(r.failures[0].first, "LP");
  EXPECT_EQ(r.failures[1].first, "PF");
  EXPECT_EQ(r.first_fracture_bone, "talus");
  EXPECT_DOUBLE_EQ(r.first_fracture_force, 3500.0);
  // No filtered file: the loading phase ends on the raw force.
  const double end_raw = next_sample(tenth_after_peak(0.002, 0.018));
  EXPECT_NEAR(r.loading_end, end_raw, 1e-12);
  EXPECT_NEAR(r.angles_loading[0], 20.0 * end_raw, 1e-12);
  EXPECT_NEAR(r.angles_loading[1], 10.0 * end_raw, 1e-12);
  EXPECT_TRUE(std::isnan(r.angles_loading[2]));  // no internal rotation channel
  EXPECT_NEAR(r.angles_whole[0], 0.4, 1e-12);
  EXPECT_NEAR(r.angles_whole[1], 0.2, 1e-12);

  // With a filtered history, the phase ends on it.
  write_filtered(dir);
  r = legsim::report::run_figures(dir);
  const double end_f = next_sample(tenth_after_peak(0.002, 0.012));
  EXPECT_NEAR(r.loading_end, end_f, 1e-12);
  EXPECT_NEAR(r.angles_loading[0], 20.0 * end_f, 1e-12);
  EXPECT_NEAR(r.angles_whole[0], 0.4, 1e-12);

  const std::string md = legsim::report::figures_markdown({r});
  EXPECT_NE(md.find("| uva-run | female05 | 1 | ok | 1,000 | 12 s | 1 | 1.0002 | 4.0 % | 0.3 % | "
                    "4000 N at 7.0 ms, CFC 600 | 5000 N | 2 | talus body, 8.0 ms, 3500 N | "
                    "0.23 / 0.12 / - rad (to 11.7 ms) | 0.40 / 0.20 / - rad |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- uva-run: LP 12.0 ms, PF 15.0 ms"), std::string::npos) << md;

  // A run without field states: its bones were not assessed, which "none" would hide.
  EXPECT_TRUE(r.fractures_assessed);
  fixture::Run no_fields = table_run();
  no_fields.extra_summary["injury"] = {{"local_assessment", false},
                                       {"fractures", nlohmann::json::array()}};
  const std::string dir2 = fixture::temp_dir("table_no_fields") + "/uva-run";
  fixture::write_run(dir2, no_fields);
  RunFigures unassessed = legsim::report::run_figures(dir2);
  EXPECT_FALSE(unassessed.fractures_assessed);
  EXPECT_TRUE(unassessed.first_fracture_bone.empty());
  EXPECT_NE(legsim::report::figures_markdown({unassessed}).find("| not assessed (no fields) |"),
            std::string::npos);
  RunFigures clean = unassessed;
  clean.fractures_assessed = true;
  EXPECT_NE(legsim::report::figures_markdown({clean}).find("| 2 | none |"), std::string::npos);

  const std::string csv = legsim::report::figures_csv({r});
  std::istringstream lines(csv);
  std::string header, row, extra;
  ASSERT_TRUE(std::getline(lines, header));
  ASSERT_TRUE(std::getline(lines, row));
  EXPECT_FALSE(std::getline(lines, extra));
  EXPECT_EQ(fields(header), fields(row));
  EXPECT_NE(row.find(",LP@0.012;PF@0.015,"), std::string::npos) << row;
  EXPECT_EQ(row.rfind("uva-run,female05,1,ok,1000,", 0), 0u) << row;
}

TEST(Table, FolderWithoutSummaryIsBadInputNamingTheFile) {
  const std::string empty = fixture::temp_dir("table_empty");
  try {
    legsim::report::run_figures(empty);
    FAIL() << "expected InputError";
  } catch (const legsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  // The command: exit status 2, and a good folder's table written to --out.
  int status = -1;
  CLI::App app{"legsim"};
  legsim::report::add_table_command(app, status);
  std::vector<std::string> args{"table", empty};
  std::reverse(args.begin(), args.end());
  app.parse(args);
  EXPECT_EQ(status, legsim::exit_code::bad_input);

  const std::string dir = fixture::temp_dir("table_cli") + "/run";
  fixture::write_run(dir, table_run());
  CLI::App app2{"legsim"};
  legsim::report::add_table_command(app2, status);
  std::vector<std::string> args2{"table", dir, "--csv", "--out", dir + "/t.csv"};
  std::reverse(args2.begin(), args2.end());
  app2.parse(args2);
  EXPECT_EQ(status, 0);
  std::ifstream t(dir + "/t.csv");
  std::string first;
  ASSERT_TRUE(std::getline(t, first));
  EXPECT_EQ(first.rfind("run,size,level,", 0), 0u);
}
