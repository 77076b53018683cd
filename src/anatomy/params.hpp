#pragma once
// Parameters of the generated leg: loaded from data/anatomy/anatomy.yaml (male50 base values),
// scaled to a preset by ANSUR II ratios (lengths and breadths separately), then overridden.
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace legsim::anatomy {

struct RigidBodyTarget {
  std::string name;
  double mass = 0;                  // kg
  std::array<double, 3> cg{};       // m, heel-origin SAE frame (z down)
  std::array<double, 3> inertia{};  // kg m^2, principal
  std::string source;
};

struct PartProps {
  double thickness = 0;    // m (shell parts), 0 for solids
  double density = 0;      // kg/m^3
  double target_mass = 0;  // kg, 0 when the thesis gives none
  std::string source;
};

struct Attachment {
  std::string name, bone;
  double tau = 0, theta = 0;  // theta in rad
  double radius = 0;          // m: the patch's own spread; 0 takes attachment_radius
};

struct AnatomyParams {
  std::string preset;
  std::string data_file;
  // SI values (m, rad, or dimensionless) by parameter name.
  std::map<std::string, double> values;
  std::map<std::string, std::string> sources;
  std::map<std::string, PartProps> parts;
  std::vector<RigidBodyTarget> rigid_bodies;
  std::vector<Attachment> attachments;
  // Scale factor of each scale group relative to male50 (1 for male50 without stature override).
  std::map<std::string, double> scale;

  // Value by name; throws InputError naming the parameter if it does not exist.
  double get(const std::string& name) const;
};

// Folder holding the anatomy data: $LEGSIM_DATA_DIR/anatomy if set, else the source tree's.
std::string anatomy_data_dir();

// Loads the preset (female05, male50, male95) and applies overrides (NAME=VALUE in the data file's
// units: mm, deg). The override "stature" (mm) rescales every group through the ANSUR fits;
// "PART.thickness" (mm) and "PART.density" (kg/m3) set a row of the parts table.
AnatomyParams load_anatomy_params(const std::string& preset,
                                  const std::vector<std::pair<std::string, double>>& overrides);

}  // namespace legsim::anatomy
