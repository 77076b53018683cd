#pragma once
// Thresholds and tolerance tables for the injury assessment, read from data/injury/criteria.yaml
// (compiled in as the default) or a user file with the same layout.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace legsim::injury {

struct BoneLimits {
  double cortical_yield = 0, trabecular_yield = 0;  // von Mises yield, Pa
  double crush_principal = 0, crush_pressure = 0;   // Pa, cortical bone (shells)
  double trabecular_crush_principal = 0, trabecular_crush_pressure = 0;  // Pa, solids
  // Which of the bone's elements can make a fracture (fracture_from of the data file); the others
  // are assessed and reported all the same. Neither: the bone is reported but never fractures.
  bool fracture_from_shells = true, fracture_from_solids = true;
};

struct CriticalValues {
  double force = 0, moment = 0;  // N, N m
};

struct Tolerance {
  std::string name, channel;
  double limit = 0;
  int sign = 1;       // 1: positive values, -1: negative values (magnitude), 0: absolute value
  double hold = 0.0;  // s the value must stay past the limit
};

// How much of a region must be past a criterion for a fracture: a share of its shells' area or
// of its solids' volume (0: any one element, the element-peak criterion).
struct FractureExtent {
  double shell_area_fraction = 0, solid_volume_fraction = 0;
};

struct CriteriaData {
  std::string source;  // file the data came from
  std::map<std::string, BoneLimits> bones;
  FractureExtent fracture_extent;
  std::vector<std::string> shear_words, crush_words, crush_bones;
  std::map<std::string, CriticalValues> tibia_index, revised_tibia_index;
  int tibia_cfc = 600;
  double kuppa_mu = 0, kuppa_sigma = 0, kuppa_b0 = 0, kuppa_b1 = 0;
  std::array<double, 4> ncap_tibia_index{}, ncap_tibia_compression{};
  std::vector<Tolerance> tolerances;
  std::string share_tibia_set, share_fibula_set;
  std::vector<std::string> cop_sets;
  Vec3 axial_direction{0, 0, 1};

  // "shear" or "crush" for a region of a bone (region_modes of the data file).
  std::string region_mode(const std::string& bone, const std::string& region) const;
};

// The compiled-in data/injury/criteria.yaml.
const CriteriaData& default_criteria();
// Reads a criteria file; InputError naming file, line and the expected key on any problem.
CriteriaData load_criteria(const std::string& path);
CriteriaData parse_criteria(const std::string& text, const std::string& source);

}  // namespace legsim::injury
