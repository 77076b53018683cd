// Fracture classification from synthetic element stress histories (model-spec.md section 10:
// von Mises against yield for shear regions, principal stress or pressure for crush regions;
// thresholds from thesis Table 4.1 via data/injury/criteria.yaml) and region assignment.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "injury/assess.hpp"
#include "result_fixture.hpp"

using legsim::injury::SymTensor;
using nlohmann::json;

namespace {

// Ramps from 0 at t = 0 to full at 20 ms, the last state.
double ramp(double t) {
  return t / 0.020;
}

fixture::Run classification_run() {
  fixture::Run run;
  const auto mesh = run.mesh;
  run.stress = [mesh](size_t c, double t) {
    const double r = ramp(t);
    const bool shell = mesh.types[c] == 9;
    switch (mesh.region[c]) {
      case 2:  // diaphysis cortex in torsion: pure shear 150 MPa, von Mises 259.8 MPa
        return shell ? SymTensor{0, 0, 0, r * 150e6, 0, 0} : SymTensor{};
      case 3:  // pilon crushed: von Mises 100 MPa, pressure 183.3 MPa, third principal -250 MPa
        return SymTensor{r * -150e6, r * -150e6, r * -250e6, 0, 0, 0};
      case 4:  // lateral malleolus: shear 100 MPa, von Mises 173 MPa < 196.5 MPa yield
        return SymTensor{0, 0, 0, r * 100e6, 0, 0};
      case 5:  // talus in shear: von Mises 173 > 120 MPa yield, but principal 100 < 120 MPa
        return SymTensor{0, 0, 0, 0, r * 100e6, 0};
      default:
        return SymTensor{};
    }
  };
  return run;
}

// The text of the shipped criteria file, for tests that change one value of it.
std::string shipped_criteria() {
  std::ifstream in(LEGSIM_SOURCE_DIR "/data/injury/criteria.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const json& region(const json& injury, const std::string& name) {
  for (const auto& r : injury["regions"])
    if (r["name"] == name) return r;
  throw std::runtime_error("no region " + name);
}

}  // namespace

TEST(InjuryLocal, ShearAndCrushFracturesWithTriggeringCriterion) {
  const std::string dir = fixture::temp_dir("local_classify");
  fixture::write_run(dir, classification_run());
  const json inj = legsim::injury::assess_result_dir(dir, {});
  ASSERT_EQ(inj["fractures"].size(), 2u) << inj["fractures"].dump(1);
  // Pilon: in its trabecular solids the pressure passes the trabecular crush pressure (30 / 3 MPa)
  // at 1.1 ms, first seen in the 5 ms state; in its cortex it passes 65.5 MPa (yield / 3) only at
  // 7.2 ms and the third principal 196.5 MPa at 15.7 ms. Von Mises (100 MPa) would have missed the
  // cortex's.
  const json& pilon = inj["fractures"][0];
  EXPECT_EQ(pilon["bone"], "tibia");
  EXPECT_EQ(pilon["region"], "pilon");
  EXPECT_EQ(pilon["criterion"], "pressure");
  EXPECT_EQ(pilon["elements"], "solids");
  EXPECT_NEAR(pilon["time"].get<double>(), 0.005, 1e-12);
  EXPECT_NEAR(pilon["value"].get<double>(), 550e6 / 3, 1e-3);
  EXPECT_NEAR(pilon["threshold"].get<double>(), 10.0e6, 1e-3);
  // Diaphysis: von Mises sqrt(3) 150 MPa against the cortical yield 196.5 MPa (crossing 15.1 ms).
  const json& shaft = inj["fractures"][1];
  EXPECT_EQ(shaft["region"], "diaphysis");
  EXPECT_EQ(shaft["criterion"], "von_mises");
  EXPECT_NEAR(shaft["time"].get<double>(), 0.020, 1e-12);
  EXPECT_NEAR(shaft["value"].get<double>(), std::sqrt(3.0) * 150e6, 1e3);
  EXPECT_NEAR(shaft["threshold"].get<double>(), 196.5e6, 1e-3);
  // The crush criteria ignore the talus's shear (principal 100 < 120 MPa) though it is past yield.
  EXPECT_TRUE(region(inj, "body")["past_yield"]["count"] == 4);
  EXPECT_EQ(region(inj, "body")["mode"], "crush");
  EXPECT_EQ(region(inj, "lateral_malleolus")["mode"], "shear");
  for (const auto& f : inj["fractures"]) EXPECT_NE(f["bone"], "talus");
  for (const auto& f : inj["fractures"]) EXPECT_NE(f["bone"], "fibula");
}

// Region assignment: every generated cell lands in the region of its region_id, with the bone and
// name of summary.json "regions"; yield fractions split solids (volume) and shells (area).
TEST(InjuryLocal, RegionAssignmentOnGeneratedMesh) {
  const std::string dir = fixture::temp_dir("local_regions");
  const fixture::Run run = classification_run();
  fixture::write_run(dir, run);
  const json inj = legsim::injury::assess_result_dir(dir, {});
  ASSERT_EQ(inj["regions"].size(), 5u);
  for (int id = 1; id <= 5; ++id) {
    const json& r = inj["regions"][static_cast<size_t>(id - 1)];
    EXPECT_EQ(r["id"], id);
    EXPECT_EQ(r["elements"].get<size_t>(), run.mesh.cells_in_region(id).size()) << r["name"];
  }
  EXPECT_EQ(region(inj, "proximal_epiphysis")["elements"], 24);  // 8 hexes + 16 shells
  EXPECT_EQ(region(inj, "lateral_malleolus")["elements"], 2);
  EXPECT_EQ(region(inj, "body")["bone"], "talus");
  // Pilon: trabecular solids (yield 30 MPa) all past yield at von Mises 100 MPa; the cortex is not.
  EXPECT_DOUBLE_EQ(region(inj, "pilon")["past_yield"]["volume_fraction"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(region(inj, "pilon")["past_yield"]["area_fraction"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(region(inj, "diaphysis")["past_yield"]["area_fraction"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(region(inj, "diaphysis")["past_yield"]["volume_fraction"].get<double>(), 0.0);
  EXPECT_NEAR(region(inj, "pilon")["peak_pressure"]["value"].get<double>(), 550e6 / 3, 1e-3);
  EXPECT_NEAR(region(inj, "pilon")["peak_pressure"]["time"].get<double>(), 0.020, 1e-12);
  const json& p3 = region(inj, "pilon")["peak_compression_principal3"];
  EXPECT_NEAR(p3["value"].get<double>(), 250e6, 1e-3);
  const int64_t e = p3["element"].get<int64_t>();
  EXPECT_EQ(run.mesh.region[static_cast<size_t>(e - 1)], 3);  // element ids are index + 1
  EXPECT_TRUE(region(inj, "proximal_epiphysis")["past_yield"]["first_time"].is_null());
}

TEST(InjuryLocal, CellMeasureOfUnitHexAndQuad) {
  legsim::injury::VtuState s;
  s.points = {{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0},
              {0, 0, 4}, {2, 0, 4}, {2, 3, 4}, {0, 3, 4}};
  s.connectivity = {0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3};
  s.offsets = {8, 12};
  s.types = {12, 9};
  EXPECT_NEAR(legsim::injury::cell_measure(s, 0), 24.0, 1e-12);
  EXPECT_NEAR(legsim::injury::cell_measure(s, 1), 6.0, 1e-12);
}

// Thresholds are data: raising the tibia crush limits in a user file removes the pilon fracture.
TEST(InjuryLocal, ThresholdsConfigurableFromCriteriaFile) {
  const std::string dir = fixture::temp_dir("local_thresholds");
  fixture::write_run(dir, classification_run());
  std::string text = shipped_criteria();
  const size_t pos = text.find("tibia:");
  ASSERT_NE(pos, std::string::npos);
  for (const auto& [old_value, new_value] : std::vector<std::pair<std::string, std::string>>{
           {"crush_principal: 196.5e6, crush_pressure: 65.5e6",
            "crush_principal: 300.0e6, crush_pressure: 200.0e6"},
           {"trabecular_crush_principal: 30.0e6, trabecular_crush_pressure: 10.0e6",
            "trabecular_crush_principal: 300.0e6, trabecular_crush_pressure: 200.0e6"}}) {
    const size_t at = text.find(old_value, pos);
    ASSERT_NE(at, std::string::npos) << old_value;
    text.replace(at, old_value.size(), new_value);
  }
  std::ofstream(dir + "/strong.yaml") << text;
  legsim::injury::InjuryOptions o;
  o.criteria_file = dir + "/strong.yaml";
  const json inj = legsim::injury::assess_result_dir(dir, o);
  ASSERT_EQ(inj["fractures"].size(), 1u);
  EXPECT_EQ(inj["fractures"][0]["region"], "diaphysis");
  EXPECT_EQ(inj["criteria_source"], dir + "/strong.yaml");
}

// Trabecular bone crushes at its own strength: 3 MPa of uniaxial compression in the talus's
// trabecular solids passes the 2.61 MPa of calcaneal cancellous bone (Follet et al. 2007,
// criteria.yaml), 2 MPa does not; as cortex (the fixture's part name) even 3 MPa is harmless
// against the 120 MPa crush limit.
TEST(InjuryLocal, TrabecularSolidsCrushAtTheTrabecularStrength) {
  for (const auto& [part_name, stress, crushed] :
       std::vector<std::tuple<std::string, double, bool>>{{"talus_trabecular", 3e6, true},
                                                          {"talus_trabecular", 2e6, false},
                                                          {"talus_cortical", 3e6, false}}) {
    SCOPED_TRACE(part_name + " at " + std::to_string(stress) + " Pa");
    fixture::Run run;
    run.mesh.parts[3]["name"] = part_name;
    const auto mesh = run.mesh;
    run.stress = [mesh, stress](size_t c, double t) {
      return mesh.region[c] == 5 ? SymTensor{0, 0, ramp(t) * -stress, 0, 0, 0} : SymTensor{};
    };
    const std::string dir = fixture::temp_dir("local_trabecular");
    fixture::write_run(dir, run);
    const json inj = legsim::injury::assess_result_dir(dir, {});
    if (!crushed) {
      EXPECT_TRUE(inj["fractures"].empty()) << inj["fractures"].dump(1);
      continue;
    }
    ASSERT_EQ(inj["fractures"].size(), 1u) << inj["fractures"].dump(1);
    EXPECT_EQ(inj["fractures"][0]["bone"], "talus");
    // In uniaxial compression the pressure (stress / 3) and the third principal stress reach
    // their limits (2.61 / 3 and 2.61 MPa) together.
    const json& f = inj["fractures"][0];
    if (f["criterion"] == "pressure")
      EXPECT_NEAR(f["threshold"].get<double>(), 0.87e6, 1e-3);
    else
      EXPECT_NEAR(f["threshold"].get<double>(), 2.61e6, 1e-3) << f["criterion"];
  }
}

TEST(InjuryLocal, CriteriaFileMissingKeyNamesLine) {
  const std::string dir = fixture::temp_dir("local_badcriteria");
  std::ofstream(dir + "/bad.yaml") << "format_version: 1\nbones:\n  tibia: {cortical_yield: 1.0}\n";
  try {
    legsim::injury::load_criteria(dir + "/bad.yaml");
    FAIL() << "expected InputError";
  } catch (const legsim::InputError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("trabecular_yield"), std::string::npos) << e.what();
  }
}

// No stress: no fracture, an empty list; add_injury_to_summary keeps the solver's keys.
TEST(InjuryLocal, NoFractureGivesEmptyListAndSummaryMerge) {
  const std::string dir = fixture::temp_dir("local_none");
  fixture::write_run(dir, fixture::Run{});
  legsim::injury::add_injury_to_summary(dir, {});
  const json s = legsim::injury::read_json_file(dir + "/summary.json");
  ASSERT_TRUE(s.contains("injury"));
  EXPECT_TRUE(s["injury"]["fractures"].is_array());
  EXPECT_TRUE(s["injury"]["fractures"].empty());
  EXPECT_EQ(s["title"], "synthetic fixture");
  EXPECT_EQ(s["regions"].size(), 5u);
  // No channels in the fixture: the global criteria say why they are missing.
  bool said = false;
  for (const auto& line : s["injury"]["skipped"])
    said |= line.get<std::string>().find("tibia_Fz") != std::string::npos;
  EXPECT_TRUE(said) << s["injury"]["skipped"].dump(1);
}

// A run without field states (--no-fields) has its bones unassessed, which its empty fracture
// list alone cannot tell from an assessed run without fracture: local_assessment says which.
TEST(InjuryLocal, RunWithoutFieldsSaysItsBonesWereNotAssessed) {
  const std::string dir = fixture::temp_dir("local_no_fields");
  fixture::write_run(dir, fixture::Run{});
  EXPECT_TRUE(legsim::injury::assess_result_dir(dir, {})["local_assessment"].get<bool>());
  std::filesystem::remove_all(dir + "/fields");
  const json inj = legsim::injury::assess_result_dir(dir, {});
  EXPECT_FALSE(inj["local_assessment"].get<bool>());
  EXPECT_TRUE(inj["fractures"].empty());
}

// The first predicted fracture carries the tibia compression at its time: the load a test that
// broke the leg reports as its peak. Pilon fracture seen at 5 ms (above); tibia_Fz a 10 kN
// half-sine from 0 to 40 ms sampled at 20 kHz, so 10 sin(pi / 8) kN then (CFC 600 changes it by
// far less than the tolerance).
TEST(InjuryLocal, FirstFractureGivesTheTibiaCompressionAtItsTime) {
  const std::string dir = fixture::temp_dir("local_first_fracture");
  fixture::Run run = classification_run();
  run.channels.names = {{"tibia_Fz", "N"}};
  run.channels.values.resize(1);
  for (int i = 0; i <= 800; ++i) {
    run.channels.time.push_back(i / 20000.0);
    run.channels.values[0].push_back(fixture::half_sine(i / 20000.0, 0.0, 0.040, 10e3));
  }
  fixture::write_run(dir, run);
  const json inj = legsim::injury::assess_result_dir(dir, {});
  ASSERT_TRUE(inj.contains("first_fracture")) << inj.dump(1);
  const json& f = inj["first_fracture"];
  EXPECT_EQ(f["region"], "pilon");
  EXPECT_NEAR(f["time"].get<double>(), 0.005, 1e-12);
  EXPECT_NEAR(f["tibia_compression"].get<double>(), 10e3 * std::sin(legsim::constants::pi / 8),
              20.0);
}

namespace {

// The shipped criteria with the fracture extent replaced.
std::string criteria_with_extent(const std::string& dir, double shell_area, double solid_volume) {
  std::string text = shipped_criteria();
  const size_t at = text.find("fracture_extent:");
  EXPECT_NE(at, std::string::npos);
  const size_t end = text.find('}', at) + 1;
  text.replace(at, end - at,
               "fracture_extent: {shell_area_fraction: " + std::to_string(shell_area) +
                   ", solid_volume_fraction: " + std::to_string(solid_volume) + "}");
  const std::string path = dir + "/extent.yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// A region fractures when the elements past its criterion make up the critical share of it, not
// when its worst element does. The talus's four equal trabecular hexes pass 2.61 MPa of
// compression one by one, first seen in the 5, 10, 15 and 20 ms states: a share of 0 gives the
// first element's time, 0.3 the second's (half the volume), 0.6 the third's, 0.8 the fourth's;
// with one element alone past it, a share of 0.3 predicts no fracture.
TEST(InjuryLocal, FractureNeedsTheCriticalShareOfTheRegion) {
  for (const bool all : {true, false}) {
    fixture::Run run;
    run.mesh.parts[3]["name"] = "talus_trabecular";
    const auto mesh = run.mesh;
    const std::vector<size_t> talus = mesh.cells_in_region(5);
    ASSERT_EQ(talus.size(), 4u);
    // Crossing at ramp 0.2, 0.45, 0.7 and 0.95 (4, 9, 14 and 19 ms).
    const double factor[4] = {2.61 / 0.2, 2.61 / 0.45, 2.61 / 0.7, 2.61 / 0.95};
    run.stress = [mesh, talus, factor, all](size_t c, double t) {
      for (size_t j = 0; j < talus.size(); ++j)
        if (talus[j] == c && (all || j == 0))
          return SymTensor{0, 0, -ramp(t) * factor[j] * 1e6, 0, 0, 0};
      return SymTensor{};
    };
    const std::string dir = fixture::temp_dir(all ? "local_extent_all" : "local_extent_one");
    fixture::write_run(dir, run);
    for (const auto& [share, time] : std::vector<std::pair<double, double>>{
             {0.0, 0.005}, {0.3, 0.010}, {0.6, 0.015}, {0.8, 0.020}}) {
      SCOPED_TRACE((all ? "all four, share " : "one alone, share ") + std::to_string(share));
      legsim::injury::InjuryOptions o;
      o.criteria_file = criteria_with_extent(dir, 0.0, share);
      const json inj = legsim::injury::assess_result_dir(dir, o);
      const json& crit = region(inj, "body")["criteria"];
      ASSERT_FALSE(crit.empty());
      if (!all && share > 0) {
        EXPECT_TRUE(inj["fractures"].empty()) << inj["fractures"].dump(1);
        for (const auto& k : crit)
          EXPECT_NEAR(k["past"]["volume_fraction"].get<double>(), 0.25, 1e-12);
        continue;
      }
      ASSERT_EQ(inj["fractures"].size(), 1u) << inj["fractures"].dump(1);
      const json& f = inj["fractures"][0];
      EXPECT_EQ(f["region"], "body");
      EXPECT_EQ(f["elements"], "solids");
      EXPECT_NEAR(f["time"].get<double>(), time, 1e-12);
      EXPECT_NEAR(f["first_element_time"].get<double>(), 0.005, 1e-12);
      EXPECT_NEAR(f["past"]["volume_fraction"].get<double>(), all ? 1.0 : 0.25, 1e-12);
    }
  }
}

// The share is a fraction: a value outside [0, 1) is refused with the file and line.
TEST(InjuryLocal, FractureExtentOutsideZeroToOneIsRefused) {
  const std::string dir = fixture::temp_dir("local_extent_bad");
  const std::string path = criteria_with_extent(dir, 0.1, 1.5);
  int line = 0;
  {
    std::ifstream in(path);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
      if (l.rfind("fracture_extent:", 0) == 0) line = n;
  }
  ASSERT_GT(line, 0);
  try {
    legsim::injury::load_criteria(path);
    FAIL() << "expected InputError";
  } catch (const legsim::InputError& e) {
    EXPECT_EQ(e.where().line, line);
    EXPECT_NE(std::string(e.what()).find("solid_volume_fraction"), std::string::npos) << e.what();
  }
}

// fracture_from says which elements of a bone can make its fracture: with the talus's limited to
// its shells, or to none (a bone reported but not judged, as the shipped femur), 3 MPa of
// compression in its trabecular solids is still reported as past the criterion (ratio 3 / 2.61),
// but predicts no fracture; the region names the populations it was judged by; an unknown word is
// refused at its line.
TEST(InjuryLocal, FractureFromLimitsWhichElementsCanFractureABone) {
  fixture::Run run;
  run.mesh.parts[3]["name"] = "talus_trabecular";
  const auto mesh = run.mesh;
  run.stress = [mesh](size_t c, double t) {
    return mesh.region[c] == 5 ? SymTensor{0, 0, ramp(t) * -3e6, 0, 0, 0} : SymTensor{};
  };
  const std::string dir = fixture::temp_dir("local_fracture_from");
  fixture::write_run(dir, run);
  const std::string text = shipped_criteria();
  const size_t talus = text.find("  talus:");
  ASSERT_NE(talus, std::string::npos);
  const size_t at = text.find("fracture_from: [solids]", talus);
  ASSERT_NE(at, std::string::npos);
  for (const auto& [words, fractures] : std::vector<std::pair<std::string, size_t>>{
           {"[solids]", 1}, {"[shells]", 0}, {"[shells, solids]", 1}, {"[]", 0}}) {
    SCOPED_TRACE(words);
    std::string t = text;
    t.replace(at, std::string("fracture_from: [solids]").size(), "fracture_from: " + words);
    std::ofstream(dir + "/from.yaml") << t;
    legsim::injury::InjuryOptions o;
    o.criteria_file = dir + "/from.yaml";
    const json inj = legsim::injury::assess_result_dir(dir, o);
    EXPECT_EQ(inj["fractures"].size(), fractures) << inj["fractures"].dump(1);
    bool exceeded = false;
    for (const auto& k : region(inj, "body")["criteria"]) exceeded |= k["exceeded"].get<bool>();
    EXPECT_TRUE(exceeded);
    std::string judged = "[";
    for (const auto& w : region(inj, "body")["fracture_from"])
      judged += (judged.size() > 1 ? ", " : "") + w.get<std::string>();
    EXPECT_EQ(judged + "]", words);
  }
  std::string t = text;
  t.replace(at, std::string("fracture_from: [solids]").size(), "fracture_from: [bricks]");
  std::ofstream(dir + "/bad.yaml") << t;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  try {
    legsim::injury::load_criteria(dir + "/bad.yaml");
    FAIL() << "expected InputError";
  } catch (const legsim::InputError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find("bricks"), std::string::npos) << e.what();
  }
}
