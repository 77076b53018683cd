// Parameter loading: presets from ANSUR II, overrides, data-folder override, error reporting.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "anatomy/params.hpp"
#include "core/error.hpp"
#include "scratch.hpp"

namespace legsim::anatomy {
namespace {

TEST(AnatomyParams, Male50IsTheBase) {
  const AnatomyParams p = load_anatomy_params("male50", {});
  // Thesis Table 5.1 tibia length 390 mm; SI inside.
  EXPECT_NEAR(p.get("tibia_length"), 0.390, 1e-12);
  EXPECT_NEAR(p.scale.at("leg_length"), 1.0, 1e-12);
  EXPECT_NEAR(p.get("ankle_axis_frontal_inclination"), 10.0 * 3.14159265358979 / 180, 1e-9);
}

TEST(AnatomyParams, PresetsScaleLengthsAndBreadthsSeparatelyByAnsurRatios) {
  // ANSUR II: tibia length proxy 338 / 394 mm, bimalleolar breadth 61 / 75 mm (female p5 / male
  // p50).
  const AnatomyParams f = load_anatomy_params("female05", {});
  EXPECT_NEAR(f.get("tibia_length") / 0.390, 338.0 / 394.0, 1e-9);
  EXPECT_NEAR(f.get("malleolar_spacing") / 0.0645, 61.0 / 75.0, 1e-9);
  EXPECT_NE(f.scale.at("leg_length"), f.scale.at("leg_breadth"));
  const AnatomyParams m = load_anatomy_params("male95", {});
  EXPECT_NEAR(m.get("foot_length") / 0.271, 293.0 / 271.0, 1e-9);
}

TEST(AnatomyParams, UnknownPresetNamesIt) {
  try {
    load_anatomy_params("male99", {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("male99"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("anatomy.yaml"), std::string::npos);
  }
}

TEST(AnatomyParams, UnknownOverrideNamesIt) {
  try {
    load_anatomy_params("male50", {{"tibia_lenght", 400}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tibia_lenght"), std::string::npos);
  }
}

TEST(AnatomyParams, OverrideInFileUnits) {
  const AnatomyParams p =
      load_anatomy_params("male50", {{"tibia_length", 400}, {"gap_talus_tibia", 1.5}});
  EXPECT_NEAR(p.get("tibia_length"), 0.400, 1e-12);
  EXPECT_NEAR(p.get("gap_talus_tibia"), 0.0015, 1e-12);
}

TEST(AnatomyParams, PartOverrideSetsTheShellThicknessInMillimetres) {
  const AnatomyParams p = load_anatomy_params(
      "male50", {{"talus_cortical.thickness", 0.35}, {"calcaneus_trabecular.density", 900}});
  EXPECT_NEAR(p.parts.at("talus_cortical").thickness, 0.35e-3, 1e-15);
  EXPECT_EQ(p.parts.at("talus_cortical").source, "override");
  EXPECT_DOUBLE_EQ(p.parts.at("calcaneus_trabecular").density, 900.0);
  // The other rows keep the data file's values (calcaneus cortex 0.10 mm).
  EXPECT_NEAR(p.parts.at("calcaneus_cortical").thickness, 0.10e-3, 1e-15);
}

TEST(AnatomyParams, BadPartOverrideNamesPartAndField) {
  auto message = [](const std::string& name, double v) {
    try {
      load_anatomy_params("male50", {{name, v}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("talus_cortcal.thickness", 0.3).find("no part 'talus_cortcal'"),
            std::string::npos);
  EXPECT_NE(message("talus_cortical.thicknes", 0.3).find("thickness (mm) or density"),
            std::string::npos);
  EXPECT_NE(message("talus_trabecular.thickness", 0.3).find("solid part"), std::string::npos);
  EXPECT_NE(message("talus_cortical.thickness", -1).find("positive"), std::string::npos);
}

TEST(AnatomyParams, StatureOverrideFollowsAnsurFits) {
  // reference/anatomy.md: men's foot length = 30.1 + 0.1373 S.
  const AnatomyParams p = load_anatomy_params("male50", {{"stature", 1900}});
  const double ratio = (30.1 + 0.1373 * 1900) / (30.1 + 0.1373 * 1755);
  EXPECT_NEAR(p.get("foot_length") / 0.271, ratio, 1e-9);
  EXPECT_THROW(load_anatomy_params("male50", {{"stature", 50}}), InputError);
}

class DataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    // In the process's own folder: ctest runs the DataDir tests in parallel, and one's TearDown
    // would remove the other's files.
    dir_ = legsim::test::scratch_dir() / "anatomy_test_data";
    std::filesystem::create_directories(dir_ / "anatomy");
    const char* old = std::getenv("LEGSIM_DATA_DIR");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("LEGSIM_DATA_DIR", dir_.c_str(), 1);
  }
  void TearDown() override {
    if (had_)
      setenv("LEGSIM_DATA_DIR", old_.c_str(), 1);
    else
      unsetenv("LEGSIM_DATA_DIR");
    std::filesystem::remove_all(dir_);
  }
  // Copy of the shipped file with one line replaced.
  void write_variant(const std::string& from, const std::string& to) {
    std::ifstream in(std::string(LEGSIM_SOURCE_DIR) + "/data/anatomy/anatomy.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    const auto pos = s.find(from);
    ASSERT_NE(pos, std::string::npos);
    s.replace(pos, from.size(), to);
    std::ofstream(dir_ / "anatomy" / "anatomy.yaml") << s;
  }
  std::filesystem::path dir_;
  bool had_ = false;
  std::string old_;
};

TEST_F(DataDir, EnvironmentSelectsTheDataFolder) {
  write_variant("tibia_length: [390,", "tibia_length: [377.6,");
  EXPECT_EQ(anatomy_data_dir(), (dir_ / "anatomy").string());
  EXPECT_NEAR(load_anatomy_params("male50", {}).get("tibia_length"), 0.3776, 1e-12);
}

TEST_F(DataDir, BadNumberNamesFileAndLine) {
  write_variant("tibia_length: [390,", "tibia_length: [three-ninety,");
  try {
    load_anatomy_params("male50", {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_GT(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("tibia_length"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("expected a number"), std::string::npos);
  }
}

// An attachment's optional fourth value is its own patch radius (mm); others take
// attachment_radius. A radius that is not positive names the attachment and its line.
TEST_F(DataDir, AttachmentRadiusIsReadInMillimetresAndMustBePositive) {
  write_variant("muscle_achilles_insertion: [calcaneus, 0.02, -90, 10]",
                "muscle_achilles_insertion: [calcaneus, 0.02, -90, 7.5]");
  const AnatomyParams p = load_anatomy_params("male50", {});
  double achilles = -1, other = -1;
  for (const auto& a : p.attachments) {
    if (a.name == "muscle_achilles_insertion") achilles = a.radius;
    if (a.name == "lig_ATiT_talus") other = a.radius;
  }
  EXPECT_NEAR(achilles, 7.5e-3, 1e-15);
  EXPECT_EQ(other, 0.0);
  write_variant("muscle_achilles_insertion: [calcaneus, 0.02, -90, 10]",
                "muscle_achilles_insertion: [calcaneus, 0.02, -90, 0]");
  try {
    load_anatomy_params("male50", {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_GT(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("muscle_achilles_insertion"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("radius_mm must be positive"), std::string::npos);
  }
}

}  // namespace
}  // namespace legsim::anatomy
