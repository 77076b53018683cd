#include "anatomy/params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>

#include "core/error.hpp"

namespace legsim::anatomy {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

SourceLocation where(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return SourceLocation{file, m.line + 1, m.column + 1};
}

double to_double(const std::string& file, const YAML::Node& n, const std::string& what) {
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(where(file, n), "expected a number for " + what);
  }
}

const YAML::Node require(const std::string& file, const YAML::Node& parent,
                         const std::string& key) {
  const YAML::Node n = parent[key];
  if (!n) throw InputError(where(file, parent), "missing key '" + key + "'");
  return n;
}

double unit_factor(const std::string& file, const YAML::Node& n, const std::string& unit) {
  if (unit == "mm") return 1e-3;
  if (unit == "deg") return kDeg;
  if (unit == "-") return 1.0;
  throw InputError(where(file, n), "unknown unit '" + unit + "' (expected mm, deg or -)");
}

// PART.FIELD=VALUE on the parts table (errors carry no location: the override's source, a
// scenario or --set, adds its own), in its units (thickness mm, density kg/m3): the tarsal
// cortex's thickness is a calibration knob a study varies from a scenario. (A leg model scales a
// segment's densities to its target mass, so there density sets the split between its parts.)
void apply_part_override(AnatomyParams& p, const std::string& part, const std::string& field,
                         double value) {
  const std::string name = part + "." + field;
  auto it = p.parts.find(part);
  if (it == p.parts.end())
    throw InputError("override '" + name + "': no part '" + part + "' in the parts table");
  PartProps& pp = it->second;
  double* slot = nullptr;
  double factor = 1.0;
  if (field == "thickness") {
    if (pp.thickness <= 0)
      throw InputError("override '" + name + "': part '" + part +
                       "' is a solid part (no thickness)");
    slot = &pp.thickness, factor = 1e-3;
  } else if (field == "density") {
    slot = &pp.density;
  } else {
    throw InputError("override '" + name +
                     "': expected a part field thickness (mm) or "
                     "density (kg/m3)");
  }
  if (!(value > 0))
    throw InputError("override '" + name + "': expected a positive value, got " +
                     std::to_string(value));
  *slot = value * factor;
  pp.source = "override";
}

}  // namespace

double AnatomyParams::get(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end()) throw InputError("anatomy parameter '" + name + "' does not exist");
  return it->second;
}

std::string anatomy_data_dir() {
  if (const char* env = std::getenv("LEGSIM_DATA_DIR"); env != nullptr && env[0] != '\0')
    return std::string(env) + "/anatomy";
  return std::string(LEGSIM_SOURCE_DIR) + "/data/anatomy";
}

AnatomyParams load_anatomy_params(const std::string& preset,
                                  const std::vector<std::pair<std::string, double>>& overrides) {
  const std::string file = anatomy_data_dir() + "/anatomy.yaml";
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw InputError(SourceLocation{file, 0, 0}, "cannot open the anatomy data file");
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  AnatomyParams p;
  p.preset = preset;
  p.data_file = file;

  const YAML::Node presets = require(file, root, "presets");
  const YAML::Node pre = presets[preset];
  if (!pre) {
    std::string names;
    for (const auto& kv : presets) names += " " + kv.first.as<std::string>();
    throw InputError(where(file, presets),
                     "unknown preset '" + preset + "' (expected one of:" + names + ")");
  }
  const std::string column = require(file, pre, "column").as<std::string>();
  const std::string sex = require(file, pre, "sex").as<std::string>();

  const YAML::Node ansur = require(file, root, "ansur");
  const YAML::Node cols = require(file, ansur, "columns");
  int col = -1, col_ref = -1;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (cols[i].as<std::string>() == column) col = static_cast<int>(i);
    if (cols[i].as<std::string>() == "male_p50") col_ref = static_cast<int>(i);
  }
  if (col < 0) throw InputError(where(file, pre), "preset column '" + column + "' not in ansur");
  if (col_ref < 0) throw InputError(where(file, cols), "ansur columns lack male_p50");
  auto ansur_value = [&](const std::string& dim, int c) {
    const YAML::Node row = require(file, ansur, dim);
    if (!row.IsSequence() || static_cast<int>(row.size()) <= c)
      throw InputError(where(file, row), "ansur row '" + dim + "' has too few columns");
    return to_double(file, row[c], "ansur " + dim);
  };

  // Scale factors of the preset relative to the male50 base values.
  const YAML::Node groups = require(file, root, "scale_groups");
  std::map<std::string, std::string> group_dim;
  for (const auto& kv : groups) {
    const std::string g = kv.first.as<std::string>(), dim = kv.second.as<std::string>();
    group_dim[g] = dim;
    p.scale[g] = ansur_value(dim, col) / ansur_value(dim, col_ref);
  }

  // Stature override: the preset's dimensions follow the ANSUR stature fits (ratio of the fit at
  // the new stature to the fit at the preset's own stature, so the preset is kept at its own S).
  for (const auto& [name, value] : overrides) {
    if (name != "stature") continue;
    if (!(value > 1000 && value < 2300))
      throw InputError("override stature=" + std::to_string(value) +
                       ": expected a stature in mm between 1000 and 2300");
    const double s0 = ansur_value("stature", col);
    const YAML::Node fits = require(file, require(file, root, "stature_fits"), sex);
    auto fit = [&](const std::string& dim, double s) {
      const YAML::Node f = require(file, fits, dim);
      return to_double(file, f[0], dim) + to_double(file, f[1], dim) * s;
    };
    for (auto& [g, dim] : group_dim) {
      // Tibia length follows tibiale height; malleolus height has no fit: it follows stature.
      std::string fdim = dim == "tibia_length_proxy" ? "tibiale_height" : dim;
      const double ratio = fits[fdim] ? fit(fdim, value) / fit(fdim, s0) : value / s0;
      p.scale[g] *= ratio;
    }
  }

  const YAML::Node params = require(file, root, "parameters");
  for (const auto& kv : params) {
    const std::string name = kv.first.as<std::string>();
    const YAML::Node e = kv.second;
    if (!e.IsSequence() || e.size() != 4)
      throw InputError(where(file, e),
                       "parameter '" + name + "': expected [value, unit, scale group, source]");
    const double v = to_double(file, e[0], "parameter " + name);
    const double f = unit_factor(file, e[1], e[1].as<std::string>());
    const std::string g = e[2].as<std::string>();
    double s = 1.0;
    if (g != "none") {
      auto it = p.scale.find(g);
      if (it == p.scale.end())
        throw InputError(where(file, e[2]),
                         "parameter '" + name + "': unknown scale group '" + g + "'");
      s = it->second;
    }
    p.values[name] = v * f * s;
    p.sources[name] = e[3].as<std::string>();
  }

  for (const auto& kv : require(file, root, "parts")) {
    const YAML::Node e = kv.second;
    PartProps pp;
    if (e["thickness"]) pp.thickness = 1e-3 * to_double(file, e["thickness"], "thickness");
    pp.density = to_double(file, require(file, e, "density"), "density");
    if (e["target_mass"]) pp.target_mass = 1e-3 * to_double(file, e["target_mass"], "target_mass");
    pp.source = require(file, e, "source").as<std::string>();
    p.parts[kv.first.as<std::string>()] = pp;
  }

  const double sl = p.scale.at("foot_length"), sb = p.scale.at("foot_breadth"),
               sh = p.scale.at("foot_height");
  for (const auto& kv : require(file, root, "rigid_bodies")) {
    const YAML::Node e = kv.second;
    RigidBodyTarget rb;
    rb.name = kv.first.as<std::string>();
    const double vol = sl * sb * sh;
    rb.mass = 1e-3 * to_double(file, require(file, e, "mass"), "mass") * vol;
    const YAML::Node cg = require(file, e, "cg"), in = require(file, e, "inertia");
    if (cg.size() != 3 || in.size() != 3)
      throw InputError(where(file, e),
                       "rigid body '" + rb.name + "': cg and inertia need 3 values");
    rb.cg = {1e-3 * sl * to_double(file, cg[0], "cg"), 1e-3 * sb * to_double(file, cg[1], "cg"),
             -1e-3 * sh * to_double(file, cg[2], "cg")};
    for (int i = 0; i < 3; ++i)
      rb.inertia[i] = 1e-6 * to_double(file, in[i], "inertia") * vol * sl * sl;
    rb.source = require(file, e, "source").as<std::string>();
    p.rigid_bodies.push_back(rb);
  }

  for (const auto& kv : require(file, root, "attachments")) {
    const YAML::Node e = kv.second;
    if (!e.IsSequence() || (e.size() != 3 && e.size() != 4))
      throw InputError(where(file, e), "attachment '" + kv.first.as<std::string>() +
                                           "': expected [bone, tau, theta_deg] or [bone, tau, "
                                           "theta_deg, radius_mm]");
    Attachment a;
    a.name = kv.first.as<std::string>();
    a.bone = e[0].as<std::string>();
    a.tau = to_double(file, e[1], "tau");
    a.theta = kDeg * to_double(file, e[2], "theta");
    if (e.size() == 4) {
      a.radius = 1e-3 * to_double(file, e[3], "radius_mm");
      if (!(a.radius > 0))
        throw InputError(where(file, e[3]),
                         "attachment '" + a.name + "': radius_mm must be positive");
    }
    p.attachments.push_back(a);
  }

  for (const auto& [name, value] : overrides) {
    if (name == "stature") continue;
    if (const auto dot = name.find('.'); dot != std::string::npos) {
      apply_part_override(p, name.substr(0, dot), name.substr(dot + 1), value);
      continue;
    }
    auto it = p.values.find(name);
    if (it == p.values.end())
      throw InputError("override '" + name + "': no such anatomy parameter (in " + file + ")");
    const YAML::Node e = params[name];
    p.values[name] = value * unit_factor(file, e[1], e[1].as<std::string>());
    p.sources[name] = "override";
  }
  return p;
}

}  // namespace legsim::anatomy
