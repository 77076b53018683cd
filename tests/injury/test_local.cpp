// Fracture classification from synthetic element stress histories (model-spec.md section 10:
// von Mises against yield for shear regions, principal stress or pressure for crush regions;
// thresholds from thesis Table 4.1 via data/injury/criteria.yaml) and region assignment.
#include <gtest/gtest.h>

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
  std::ifstream in(LEGSIM_SOURCE_DIR "/data/injury/criteria.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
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
