#include "injury/criteria.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace legsim::injury {

extern const char* const embedded_criteria_yaml;

namespace {

struct Reader {
  std::string source;

  SourceLocation at(const YAML::Node& n) const {
    const auto m = n.Mark();
    return SourceLocation{source, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0};
  }
  YAML::Node need(const YAML::Node& parent, const std::string& key, const std::string& what) const {
    const YAML::Node n = parent[key];
    if (!n) throw InputError(at(parent), "expected key \"" + key + "\" (" + what + ")");
    return n;
  }
  double number(const YAML::Node& parent, const std::string& key, bool positive = true) const {
    const YAML::Node n = need(parent, key, "a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(at(n), "expected a number for \"" + key + "\"");
    }
    if (positive && !(v > 0))
      throw InputError(at(n), "expected a positive number for \"" + key + "\"");
    return v;
  }
  std::string text(const YAML::Node& parent, const std::string& key) const {
    const YAML::Node n = need(parent, key, "a string");
    if (!n.IsScalar()) throw InputError(at(n), "expected a string for \"" + key + "\"");
    return n.as<std::string>();
  }
  std::vector<std::string> words(const YAML::Node& parent, const std::string& key) const {
    const YAML::Node n = need(parent, key, "a list of strings");
    if (!n.IsSequence()) throw InputError(at(n), "expected a list for \"" + key + "\"");
    std::vector<std::string> out;
    for (const auto& w : n) out.push_back(w.as<std::string>());
    return out;
  }
  std::array<double, 4> bands(const YAML::Node& parent, const std::string& key) const {
    const YAML::Node n = need(parent, key, "a list of 4 increasing limits");
    if (!n.IsSequence() || n.size() != 4)
      throw InputError(at(n), "expected a list of 4 increasing limits for \"" + key + "\"");
    std::array<double, 4> b{};
    for (size_t i = 0; i < 4; ++i) {
      b[i] = n[i].as<double>();
      if (i > 0 && !(b[i] > b[i - 1]))
        throw InputError(at(n[i]), "expected the limits of \"" + key + "\" to increase");
    }
    return b;
  }
  std::map<std::string, CriticalValues> sizes(const YAML::Node& parent,
                                              const std::string& key) const {
    const YAML::Node n = need(parent, key, "critical values per occupant size");
    std::map<std::string, CriticalValues> out;
    for (const char* size : {"female05", "male50", "male95"}) {
      const YAML::Node s = need(n, size, "{F_c, M_c}");
      out[size] = {number(s, "F_c"), number(s, "M_c")};
    }
    return out;
  }
};

bool contains_word(const std::string& name, const std::vector<std::string>& words) {
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& w) { return name.find(w) != std::string::npos; });
}

}  // namespace

std::string CriteriaData::region_mode(const std::string& bone, const std::string& region) const {
  if (contains_word(region, crush_words)) return "crush";
  if (contains_word(region, shear_words)) return "shear";
  if (std::find(crush_bones.begin(), crush_bones.end(), bone) != crush_bones.end()) return "crush";
  return "shear";
}

CriteriaData parse_criteria(const std::string& text, const std::string& source) {
  Reader r{source};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{source, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (!root.IsMap())
    throw InputError(SourceLocation{source, 1, 1}, "expected a mapping at the top");
  if (r.number(root, "format_version") != 1)
    throw InputError(r.at(root["format_version"]), "expected format_version 1");
  CriteriaData d;
  d.source = source;
  const YAML::Node bones = r.need(root, "bones", "limits per bone");
  if (!bones.IsMap()) throw InputError(r.at(bones), "expected a mapping of bones");
  for (const auto& kv : bones) {
    const YAML::Node b = kv.second;
    BoneLimits lim{r.number(b, "cortical_yield"),
                   r.number(b, "trabecular_yield"),
                   r.number(b, "crush_principal"),
                   r.number(b, "crush_pressure"),
                   r.number(b, "trabecular_crush_principal"),
                   r.number(b, "trabecular_crush_pressure")};
    const std::vector<std::string> from = r.words(b, "fracture_from");
    lim.fracture_from_shells = lim.fracture_from_solids = false;
    for (const auto& w : from) {
      if (w == "shells")
        lim.fracture_from_shells = true;
      else if (w == "solids")
        lim.fracture_from_solids = true;
      else
        throw InputError(
            r.at(b["fracture_from"]),
            "expected \"shells\" or \"solids\" in \"fracture_from\", found \"" + w + "\"");
    }
    d.bones[kv.first.as<std::string>()] = lim;
  }
  const YAML::Node ext =
      r.need(root, "fracture_extent", "{shell_area_fraction, solid_volume_fraction}");
  d.fracture_extent = {r.number(ext, "shell_area_fraction", false),
                       r.number(ext, "solid_volume_fraction", false)};
  for (const char* key : {"shell_area_fraction", "solid_volume_fraction"}) {
    const double f = ext[key].as<double>();
    if (!(f >= 0 && f < 1))
      throw InputError(r.at(ext[key]),
                       std::string("expected a fraction in [0, 1) for \"") + key + "\"");
  }
  const YAML::Node modes = r.need(root, "region_modes", "shear/crush words");
  d.shear_words = r.words(modes, "shear_words");
  d.crush_words = r.words(modes, "crush_words");
  d.crush_bones = r.words(modes, "crush_bones");
  const YAML::Node ti = r.need(root, "tibia_index", "Tibia Index critical values");
  d.tibia_index = r.sizes(root, "tibia_index");
  d.tibia_cfc = static_cast<int>(r.number(ti, "cfc"));
  d.revised_tibia_index = r.sizes(root, "revised_tibia_index");
  const YAML::Node k = r.need(root, "kuppa", "risk curve coefficients");
  const YAML::Node leg = r.need(k, "leg_rti", "{mu, sigma}"),
                   ankle = r.need(k, "ankle_force", "{b0, b1}");
  d.kuppa_mu = r.number(leg, "mu", false);
  d.kuppa_sigma = r.number(leg, "sigma");
  d.kuppa_b0 = r.number(ankle, "b0", false);
  d.kuppa_b1 = r.number(ankle, "b1");
  const YAML::Node ncap = r.need(root, "euro_ncap", "band limits");
  d.ncap_tibia_index = r.bands(ncap, "tibia_index");
  d.ncap_tibia_compression = r.bands(ncap, "tibia_compression");
  const YAML::Node tol = r.need(root, "tolerances", "a list of tolerances");
  if (!tol.IsSequence()) throw InputError(r.at(tol), "expected a list of tolerances");
  for (const auto& t : tol) {
    Tolerance x{r.text(t, "name"), r.text(t, "channel"), r.number(t, "limit"),
                static_cast<int>(r.number(t, "sign", false)), r.number(t, "hold", false)};
    if (x.sign < -1 || x.sign > 1) throw InputError(r.at(t["sign"]), "expected sign -1, 0 or 1");
    if (x.hold < 0) throw InputError(r.at(t["hold"]), "expected hold >= 0");
    d.tolerances.push_back(x);
  }
  const YAML::Node lp = r.need(root, "load_paths", "node set names");
  const YAML::Node share = r.need(lp, "axial_share", "{tibia, fibula}");
  d.share_tibia_set = r.text(share, "tibia");
  d.share_fibula_set = r.text(share, "fibula");
  d.cop_sets = r.words(lp, "centre_of_pressure");
  const YAML::Node ax = r.need(lp, "axial_direction", "[x, y, z]");
  if (!ax.IsSequence() || ax.size() != 3) throw InputError(r.at(ax), "expected [x, y, z]");
  d.axial_direction = normalized(Vec3{ax[0].as<double>(), ax[1].as<double>(), ax[2].as<double>()});
  if (norm(d.axial_direction) == 0) throw InputError(r.at(ax), "expected a non-zero direction");
  return d;
}

const CriteriaData& default_criteria() {
  static const CriteriaData d =
      parse_criteria(embedded_criteria_yaml, "data/injury/criteria.yaml (built in)");
  return d;
}

CriteriaData load_criteria(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open criteria file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_criteria(ss.str(), path);
}

}  // namespace legsim::injury
