#include "io/scenario.hpp"

#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/keyword_reader.hpp"

namespace legsim {

namespace fs = std::filesystem;
using yaml::Map;

namespace {

int require_node(const Map& m, const Model& model, int64_t id, const char* key) {
  const int i = model.node_index(id);
  if (i < 0) m.error(key, fmt::format("node {} is not defined", id));
  return i;
}

void read_model_section(const Map& root, Model& model) {
  if (!root.has("model")) return;
  const Map m = root.map("model");
  m.allow({"keyword", "keyword_units", "nodes", "hexes", "shells", "boxes"});
  if (m.has("keyword")) {
    UnitSystem units;
    const std::string uname = m.str("keyword_units", "SI");
    if (!UnitSystem::from_name(uname, units)) {
      std::string list;
      for (const auto& n : UnitSystem::names()) list += (list.empty() ? "" : ", ") + n;
      m.error("keyword_units",
              fmt::format("unknown unit system '{}'; expected one of: {}", uname, list));
    }
    std::vector<std::string> files;
    const YAML::Node k = m.node("keyword");
    if (k.IsScalar())
      files.push_back(k.Scalar());
    else if (k.IsSequence())
      for (const auto& f : k) files.push_back(f.Scalar());
    else
      m.error("keyword", "expected a file name or a list of file names");
    for (const auto& f : files) {
      fs::path p = fs::path(f).is_absolute() ? fs::path(f) : fs::path(m.file()).parent_path() / f;
      if (!fs::exists(p))
        m.error("keyword", fmt::format("keyword file '{}' does not exist", p.string()));
      KeywordOptions ko;
      ko.units = units;
      read_keyword_file(p.string(), ko, model);
    }
    model.input_units = units;
  }
  if (m.has("nodes")) {
    for (const auto& r : m.rows("nodes", 4, 4))
      model.nodes.add(static_cast<int64_t>(r[0]), r[1], r[2], r[3]);
  }
  model.index_nodes();
  // Structured boxes of hexahedra: the quickest way to write a test or an example.
  for (const Map& b : yaml::seq_of_maps(m, "boxes")) {
    b.allow({"part", "origin", "size", "divisions", "first_node_id", "first_element_id"});
    const int64_t part = b.integer("part");
    const Vec3 o = b.vec3("origin"), sz = b.vec3("size");
    const auto div = b.int_list("divisions");
    if (div.size() != 3 || div[0] < 1 || div[1] < 1 || div[2] < 1)
      b.error("divisions", "expected three positive integers [nx, ny, nz]");
    if (!(sz.x > 0 && sz.y > 0 && sz.z > 0)) b.error("size", "every size must be > 0");
    int64_t nid = b.integer(
        "first_node_id", model.nodes.size()
                             ? *std::max_element(model.nodes.id.begin(), model.nodes.id.end()) + 1
                             : 1);
    int64_t eid = b.integer(
        "first_element_id",
        model.hexes.size() ? *std::max_element(model.hexes.id.begin(), model.hexes.id.end()) + 1
                           : 1);
    const int64_t nx = div[0], ny = div[1], nz = div[2];
    const size_t base = model.nodes.size();
    for (int64_t k = 0; k <= nz; ++k)
      for (int64_t j = 0; j <= ny; ++j)
        for (int64_t i = 0; i <= nx; ++i)
          model.nodes.add(nid++, o.x + sz.x * i / nx, o.y + sz.y * j / ny, o.z + sz.z * k / nz);
    auto idx = [&](int64_t i, int64_t j, int64_t k) {
      return static_cast<int32_t>(base + (k * (ny + 1) + j) * (nx + 1) + i);
    };
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) {
          model.hexes.id.push_back(eid++);
          model.hexes.part_id.push_back(part);
          model.hexes.nodes.push_back({idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k),
                                       idx(i, j + 1, k), idx(i, j, k + 1), idx(i + 1, j, k + 1),
                                       idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)});
          model.hexes.where.push_back(b.loc());
        }
    model.index_nodes();
  }
  auto elements = [&](const char* key, size_t nn) {
    if (!m.has(key)) return;
    YAML::Node rows = m.node(key);
    if (!rows.IsSequence()) m.error(key, "expected a list of rows [id, part, n1, ...]");
    for (size_t r = 0; r < rows.size(); ++r) {
      const YAML::Node row = rows[r];
      const std::string w = fmt::format("model.{}[{}]", key, r);
      if (!row.IsSequence() || row.size() != nn + 2)
        throw InputError(yaml::where(m.file(), row),
                         fmt::format("{}: expected [id, part, {} node ids]", w, nn));
      std::array<int32_t, 8> n8{};
      for (size_t k = 0; k < nn; ++k) {
        const int64_t id = yaml::as_integer(m.file(), row[k + 2], w);
        const int i = model.node_index(id);
        if (i < 0)
          throw InputError(yaml::where(m.file(), row[k + 2]),
                           fmt::format("{}: node {} is not defined", w, id));
        n8[k] = i;
      }
      if (nn == 8) {
        model.hexes.id.push_back(yaml::as_integer(m.file(), row[0], w));
        model.hexes.part_id.push_back(yaml::as_integer(m.file(), row[1], w));
        model.hexes.nodes.push_back(n8);
        model.hexes.where.push_back(yaml::where(m.file(), row));
      } else {
        model.shells.id.push_back(yaml::as_integer(m.file(), row[0], w));
        model.shells.part_id.push_back(yaml::as_integer(m.file(), row[1], w));
        model.shells.nodes.push_back({n8[0], n8[1], n8[2], n8[3]});
        model.shells.thickness.push_back({0, 0, 0, 0});
        model.shells.where.push_back(yaml::where(m.file(), row));
      }
    }
  };
  elements("hexes", 8);
  elements("shells", 4);
}

// Foams (fe/foam.hpp): hysteretic_foam takes loading and unloading as curves or moduli and a
// hysteresis slope (MADYMO); low_density_foam a loading curve and unloading_scale (LS-DYNA 057 HU).
void read_foam_material(const Map& m, Model& model, Material& mat, bool hysteretic) {
  mat.kind = hysteretic ? MaterialKind::hysteretic_foam : MaterialKind::low_density_foam;
  mat.poisson = 0.0;  // the principal directions are uncoupled
  mat.density = m.positive("density");
  if (m.has("poisson_ratio"))
    m.error("poisson_ratio", "foams have no Poisson effect (the directions are uncoupled)");
  for (const char* k :
       {"yield_stress", "tangent_modulus", "hardening_curve", "failure_strain", "cowper_symonds"})
    if (m.has(k)) m.error(k, "applies to type j2_plastic only");
  if (m.has("loading_curve"))
    mat.foam_loading_curve = scenario_curve(m, "loading_curve", model);
  else if (hysteretic)
    mat.foam_loading_modulus = m.positive("loading_modulus");
  else
    m.error("low_density_foam needs 'loading_curve' (nominal stress vs strain)");
  if (hysteretic) {
    if (m.has("unloading_curve"))
      mat.foam_unloading_curve = scenario_curve(m, "unloading_curve", model);
    else if (m.has("unloading_modulus"))
      mat.foam_unloading_modulus = m.positive("unloading_modulus");
    else
      m.error("hysteretic_foam needs 'unloading_curve' or 'unloading_modulus'");
  } else {
    for (const char* k : {"unloading_curve", "unloading_modulus", "loading_modulus"})
      if (m.has(k)) m.error(k, "applies to type hysteretic_foam only");
  }
  mat.foam_unloading_scale = m.num("unloading_scale", 1.0);
  if (!(mat.foam_unloading_scale > 0 && mat.foam_unloading_scale <= 1))
    m.error("unloading_scale", "must lie in (0, 1]");
  mat.hysteresis_slope = m.non_negative("hysteresis_slope", 0.0);
  mat.foam_damping = m.non_negative("damping", 0.0);
  mat.tension_cutoff = m.num("tension_cutoff", 1e20);
  if (!(mat.tension_cutoff > 0)) m.error("tension_cutoff", "must be > 0");
  mat.compaction_strain = m.num("compaction_strain", 0.9);
  if (!(mat.compaction_strain > 0 && mat.compaction_strain < 1))
    m.error("compaction_strain", "must lie in (0, 1)");
  // The tension modulus: given, or the loading stiffness at the origin.
  if (m.has("youngs_modulus")) {
    mat.youngs = m.positive("youngs_modulus");
  } else {
    const Curve* c = mat.foam_loading_curve >= 0 ? &model.curves[mat.foam_loading_curve] : nullptr;
    mat.youngs = c ? c->slope(0.0) : mat.foam_loading_modulus;
    if (!(mat.youngs > 0))
      m.error("loading_curve", "its first segment has no positive slope: give 'youngs_modulus'");
  }
}

void read_materials(const Map& root, Model& model) {
  for (const Map& m : yaml::seq_of_maps(root, "materials")) {
    m.allow({"id",
             "name",
             "type",
             "density",
             "youngs_modulus",
             "poisson_ratio",
             "yield_stress",
             "tangent_modulus",
             "hardening_curve",
             "failure_strain",
             "cowper_symonds",
             "loading_curve",
             "unloading_curve",
             "loading_modulus",
             "unloading_modulus",
             "unloading_scale",
             "hysteresis_slope",
             "damping",
             "tension_cutoff",
             "compaction_strain"});
    Material mat;
    mat.where = m.loc();
    mat.id = m.integer("id");
    if (model.material_index(mat.id) >= 0)
      m.error("id", fmt::format("material {} is defined twice", mat.id));
    mat.name = m.str("name", "");
    const std::string type = m.choice(
        "type", {"elastic", "j2_plastic", "rigid", "hysteretic_foam", "low_density_foam"}, nullptr);
    mat.kind = type == "elastic"      ? MaterialKind::elastic
               : type == "j2_plastic" ? MaterialKind::j2_plastic
                                      : MaterialKind::rigid;
    if (type == "hysteretic_foam" || type == "low_density_foam") {
      read_foam_material(m, model, mat, type == "hysteretic_foam");
      model.materials.push_back(mat);
      continue;
    }
    for (const char* k :
         {"loading_curve", "unloading_curve", "loading_modulus", "unloading_modulus",
          "unloading_scale", "hysteresis_slope", "damping", "tension_cutoff", "compaction_strain"})
      if (m.has(k))
        m.error(k, fmt::format("applies to the foam types only (this material is {})", type));
    mat.density = m.num("density");
    if (!(mat.density > 0)) m.error("density", fmt::format("must be > 0 (got {})", mat.density));
    mat.youngs = m.num("youngs_modulus");
    if (!(mat.youngs > 0))
      m.error("youngs_modulus", fmt::format("must be > 0 (got {})", mat.youngs));
    mat.poisson = m.num("poisson_ratio", 0.3);
    if (!(mat.poisson > -1.0 && mat.poisson < 0.5))
      m.error("poisson_ratio", fmt::format("must lie in (-1, 0.5) (got {})", mat.poisson));
    if (mat.kind == MaterialKind::j2_plastic) {
      mat.yield_stress =
          m.has("hardening_curve") ? m.num("yield_stress", 0.0) : m.positive("yield_stress");
      mat.tangent_modulus = m.non_negative("tangent_modulus", 0.0);
      if (mat.tangent_modulus >= mat.youngs)
        m.error("tangent_modulus", "must be smaller than the Young's modulus");
      if (m.has("hardening_curve"))
        mat.hardening_curve = scenario_curve(m, "hardening_curve", model);
      mat.failure_strain = m.non_negative("failure_strain", 0.0);
      if (m.has("cowper_symonds")) {  // yield stress x (1 + (rate / c)^(1/p)), shells
        const Map cs = m.map("cowper_symonds");
        cs.allow({"c", "p"});
        mat.cowper_symonds_c = cs.positive("c");
        mat.cowper_symonds_p = cs.positive("p");
      }
    } else {
      for (const char* k : {"yield_stress", "tangent_modulus", "hardening_curve", "failure_strain",
                            "cowper_symonds"})
        if (m.has(k))
          m.error(k, fmt::format("applies to type j2_plastic only (this material is {})", type));
    }
    model.materials.push_back(mat);
  }
}

void read_curves(const Map& root, Model& model) {
  for (const Map& m : yaml::seq_of_maps(root, "curves")) {
    m.allow({"id", "name", "points", "scale_x", "scale_y"});
    Curve c;
    c.id = m.integer("id");
    if (model.curve_index(c.id) >= 0) m.error("id", fmt::format("curve {} is defined twice", c.id));
    c.name = m.str("name", "");
    const double sx = m.num("scale_x", 1.0), sy = m.num("scale_y", 1.0);
    for (const auto& r : m.rows("points", 2, 2)) {
      c.x.push_back(sx * r[0]);
      c.y.push_back(sy * r[1]);
    }
    const std::string why = c.validate();
    if (!why.empty()) m.error("points", why);
    model.curves.push_back(std::move(c));
  }
}

void read_parts(const Map& root, Model& model) {
  for (const Map& m : yaml::seq_of_maps(root, "parts")) {
    m.allow({"id", "name", "material", "thickness", "integration_points", "hourglass"});
    Part p;
    p.where = m.loc();
    p.id = m.integer("id");
    if (model.part_index(p.id) >= 0) m.error("id", fmt::format("part {} is defined twice", p.id));
    p.name = m.str("name", "");
    p.material_id = m.integer("material");
    if (model.material_index(p.material_id) < 0)
      m.error("material", fmt::format("material {} is not defined", p.material_id));
    // Each YAML part has its own section.
    Section s;
    s.id = -p.id;
    s.where = m.loc();
    if (m.has("thickness")) {
      s.kind = SectionKind::shell;
      s.element_formulation = 2;
      s.thickness = m.positive("thickness");
      s.through_thickness_points = static_cast<int>(m.integer("integration_points", 5));
    }
    model.sections.push_back(s);
    p.section_id = s.id;
    if (m.has("hourglass")) {
      const Map h = m.map("hourglass");
      h.allow({"form", "coefficient"});
      HourglassControl hc;
      hc.form = h.choice("form", {"viscous", "stiffness"}, "viscous") == "viscous"
                    ? HourglassForm::viscous
                    : HourglassForm::stiffness;
      hc.coefficient = h.non_negative("coefficient", 0.1);
      p.hourglass = hc;
    }
    model.parts.push_back(p);
  }
}

void read_node_sets(const Map& root, Model& model) {
  for (const Map& m : yaml::seq_of_maps(root, "node_sets")) {
    m.allow({"id", "name", "nodes", "box"});
    NodeSet ns;
    ns.id = m.integer("id");
    if (model.node_set_index(ns.id) >= 0)
      m.error("id", fmt::format("node set {} is defined twice", ns.id));
    ns.name = m.str("name", "");
    if (m.has("nodes"))
      for (int64_t id : m.int_list("nodes"))
        ns.nodes.push_back(require_node(m, model, id, "nodes"));
    if (m.has("box")) {
      // Every node inside an axis-aligned box (bounds inclusive, with a relative tolerance).
      const Map b = m.map("box");
      b.allow({"min", "max"});
      const Vec3 lo = b.vec3("min"), hi = b.vec3("max");
      const double tol = 1e-9 * (1.0 + norm(hi - lo));
      for (size_t i = 0; i < model.nodes.size(); ++i) {
        const double x = model.nodes.x[i], y = model.nodes.y[i], z = model.nodes.z[i];
        if (x >= lo.x - tol && x <= hi.x + tol && y >= lo.y - tol && y <= hi.y + tol &&
            z >= lo.z - tol && z <= hi.z + tol)
          ns.nodes.push_back(static_cast<int32_t>(i));
      }
      if (ns.nodes.empty()) m.error("box", "no node lies inside this box");
    }
    if (!m.has("nodes") && !m.has("box")) m.error("a node set needs 'nodes' or 'box'");
    model.node_sets.push_back(std::move(ns));
  }
}

uint8_t dof_mask(const Map& m, const char* key) {
  YAML::Node n = m.node(key);
  if (!n.IsSequence()) m.error(key, "expected a list such as [x, y, z]");
  uint8_t mask = 0;
  for (const auto& d : n) {
    const std::string s = d.Scalar();
    if (s == "x")
      mask |= dof_x;
    else if (s == "y")
      mask |= dof_y;
    else if (s == "z")
      mask |= dof_z;
    else if (s == "rx")
      mask |= dof_rx;
    else if (s == "ry")
      mask |= dof_ry;
    else if (s == "rz")
      mask |= dof_rz;
    else
      throw InputError(
          yaml::where(m.file(), d),
          fmt::format("{}.{}: '{}' is not one of x, y, z, rx, ry, rz", m.path(), key, s));
  }
  return mask;
}

void read_boundary(const Map& root, Model& model) {
  if (root.has("boundary")) {
    const Map b = root.map("boundary");
    b.allow({"fixed", "prescribed"});
    for (const Map& m : yaml::seq_of_maps(b, "fixed")) {
      m.allow({"nodes", "node_set", "dofs"});
      model.constraints.push_back({scenario_nodes(m, model, false), dof_mask(m, "dofs")});
    }
    for (const Map& m : yaml::seq_of_maps(b, "prescribed")) {
      m.allow({"nodes", "node_set", "dof", "kind", "curve", "scale", "birth", "death"});
      PrescribedMotion pm;
      pm.nodes = scenario_nodes(m, model, false);
      const std::string d = m.choice("dof", {"x", "y", "z"}, nullptr);
      pm.component = d == "x" ? 0 : d == "y" ? 1 : 2;
      const std::string k =
          m.choice("kind", {"velocity", "displacement", "acceleration"}, "velocity");
      pm.kind = k == "velocity"       ? MotionKind::velocity
                : k == "displacement" ? MotionKind::displacement
                                      : MotionKind::acceleration;
      pm.curve = scenario_curve(m, "curve", model);
      pm.scale = m.num("scale", 1.0);
      pm.birth = m.num("birth", 0.0);
      pm.death = m.num("death", 1e30);
      model.prescribed.push_back(pm);
    }
  }
  for (const Map& m : yaml::seq_of_maps(root, "loads")) {
    m.allow({"nodes", "node_set", "direction", "curve", "scale"});
    NodalLoad l;
    l.nodes = scenario_nodes(m, model, false);
    const Vec3 d = m.vec3("direction");
    if (!(norm(d) > 0)) m.error("direction", "must not be the zero vector");
    l.direction = normalized(d);
    l.curve = scenario_curve(m, "curve", model);
    l.scale = m.num("scale", 1.0);
    model.loads.push_back(l);
  }
  for (const Map& m : yaml::seq_of_maps(root, "initial_velocity")) {
    m.allow({"nodes", "node_set", "all", "velocity", "angular_velocity", "centre"});
    InitialVelocity iv;
    iv.all = m.boolean("all", false);
    if (!iv.all) iv.nodes = scenario_nodes(m, model, true);
    iv.velocity = m.vec3("velocity", {});
    iv.angular_velocity = m.vec3("angular_velocity", {});
    iv.centre = m.vec3("centre", {});
    model.initial_velocities.push_back(iv);
  }
  for (const Map& m : yaml::seq_of_maps(root, "rigid_walls")) {
    m.allow({"id", "point", "normal", "friction", "nodes", "node_set"});
    RigidWall w;
    w.id = m.integer("id", static_cast<int64_t>(model.rigid_walls.size()) + 1);
    w.point = m.vec3("point");
    w.normal = m.vec3("normal");
    if (!(norm(w.normal) > 0)) m.error("normal", "must not be the zero vector");
    w.friction = m.non_negative("friction", 0.0);
    if (m.has("nodes") || m.has("node_set")) w.nodes = scenario_nodes(m, model, false);
    model.rigid_walls.push_back(w);
  }
}

void read_controls(const Map& root, Model& model) {
  Controls& c = model.controls;
  if (root.has("controls")) {
    const Map m = root.map("controls");
    m.allow({"end_time", "timestep_scale", "initial_timestep", "max_timestep", "mass_scaling_dt",
             "timestep_hold", "max_added_mass_ratio", "bulk_viscosity", "hourglass", "mass_damping",
             "gravity", "energy_ratio_limits", "min_timestep_ratio"});
    // Required unless a section (a rig) has set it; what the user gives wins.
    if (m.has("end_time") || !(c.end_time > 0)) c.end_time = m.positive("end_time");
    c.timestep_scale = m.num("timestep_scale", c.timestep_scale);
    if (!(c.timestep_scale > 0 && c.timestep_scale <= 1))
      m.error("timestep_scale", "must lie in (0, 1]");
    c.initial_timestep = m.non_negative("initial_timestep", c.initial_timestep);
    c.max_timestep = m.non_negative("max_timestep", c.max_timestep);
    c.mass_scaling_dt = m.non_negative("mass_scaling_dt", c.mass_scaling_dt);
    c.timestep_hold = m.num("timestep_hold", c.timestep_hold);
    if (!(c.timestep_hold >= 0 && c.timestep_hold <= 0.2))
      m.error("timestep_hold", "must lie in [0, 0.2]");
    c.max_added_mass_ratio = m.non_negative("max_added_mass_ratio", c.max_added_mass_ratio);
    if (m.has("bulk_viscosity")) {
      const Map b = m.map("bulk_viscosity");
      b.allow({"q1", "q2"});
      c.bulk_viscosity_q1 = b.non_negative("q1", c.bulk_viscosity_q1);
      c.bulk_viscosity_q2 = b.non_negative("q2", c.bulk_viscosity_q2);
    }
    if (m.has("hourglass")) {
      const Map h = m.map("hourglass");
      h.allow({"form", "coefficient"});
      c.hourglass.form = h.choice("form", {"viscous", "stiffness"}, "viscous") == "viscous"
                             ? HourglassForm::viscous
                             : HourglassForm::stiffness;
      c.hourglass.coefficient = h.non_negative("coefficient", c.hourglass.coefficient);
    }
    c.mass_damping = m.non_negative("mass_damping", c.mass_damping);
    c.gravity = m.vec3("gravity", c.gravity);
    if (m.has("energy_ratio_limits")) {
      const YAML::Node n = m.node("energy_ratio_limits");
      if (!n.IsSequence() || n.size() != 2) m.error("energy_ratio_limits", "expected [min, max]");
      c.energy_ratio_min = yaml::as_number(m.file(), n[0], "controls.energy_ratio_limits");
      c.energy_ratio_max = yaml::as_number(m.file(), n[1], "controls.energy_ratio_limits");
      if (!(c.energy_ratio_min < 1 && c.energy_ratio_max > 1))
        m.error("energy_ratio_limits", "expected min < 1 < max");
    }
    c.min_timestep_ratio = m.non_negative("min_timestep_ratio", c.min_timestep_ratio);
  }
  if (root.has("output")) {
    const Map m = root.map("output");
    m.allow({"history_interval", "field_interval", "energy_interval", "history_nodes"});
    model.output.history_interval =
        m.non_negative("history_interval", model.output.history_interval);
    model.output.field_interval = m.non_negative("field_interval", model.output.field_interval);
    model.output.energy_interval = m.non_negative("energy_interval", model.output.energy_interval);
    if (m.has("history_nodes"))
      for (int64_t id : m.int_list("history_nodes"))
        model.output.history_nodes.push_back(require_node(m, model, id, "history_nodes"));
  }
}

}  // namespace

std::vector<int32_t> scenario_nodes(const Map& m, const Model& model, bool allow_all) {
  std::vector<int32_t> out;
  if (m.has("nodes")) {
    for (int64_t id : m.int_list("nodes")) out.push_back(require_node(m, model, id, "nodes"));
  } else if (m.has("node_set")) {
    const int64_t sid = m.integer("node_set");
    const int s = model.node_set_index(sid);
    if (s < 0) m.error("node_set", fmt::format("node set {} is not defined", sid));
    out = model.node_sets[s].nodes;
  } else {
    m.error(allow_all ? "expected 'nodes', 'node_set' or 'all: true'"
                      : "expected 'nodes' or 'node_set'");
  }
  return out;
}

int scenario_curve(const Map& m, const char* key, const Model& model) {
  const int64_t id = m.integer(key);
  const int c = model.curve_index(id);
  if (c < 0) m.error(key, fmt::format("curve {} is not defined", id));
  return c;
}

Model load_scenario_text(const std::string& text, const std::string& file) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{file, e.mark.line + 1, e.mark.column + 1},
                     "YAML syntax error: " + e.msg);
  }
  if (!doc || !doc.IsMap())
    throw InputError(SourceLocation{file, 1, 1},
                     "a scenario must be a YAML mapping with a 'version' key");
  const Map root(file, doc, "scenario");
  std::vector<const char*> keys = {
      "version",     "title",     "model",    "materials", "parts",
      "curves",      "node_sets", "boundary", "loads",     "initial_velocity",
      "rigid_walls", "controls",  "output"};
  for (const auto& s : scenario_sections()) keys.push_back(s.key);
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find_if(keys.begin(), keys.end(), [&](const char* a) { return k == a; }) ==
        keys.end()) {
      std::string list;
      for (const char* a : keys) list += std::string(list.empty() ? "" : ", ") + a;
      throw InputError(yaml::where(file, it->first),
                       fmt::format("unknown top-level key '{}'; expected one of: {}", k, list));
    }
  }
  const int64_t version = root.integer("version");
  if (version != kScenarioVersion)
    root.error("version", fmt::format("this legsim reads scenario format version {} (got {})",
                                      kScenarioVersion, version));
  Model model;
  model.source = file;
  model.title = root.str("title", fs::path(file).stem().string());
  // Curves and materials first: the keyword decks a model includes may refer to neither, but the
  // YAML parts and conditions refer to all of them.
  read_model_section(root, model);
  read_curves(root, model);
  read_materials(root, model);
  read_parts(root, model);
  read_node_sets(root, model);
  read_boundary(root, model);
  for (const auto& s : scenario_sections())
    if (root.has(s.key)) s.handler(root, model);
  // After the sections: a rig sets its own controls and outputs, and the user's keys override
  // them (a key left out keeps the value before it: the default, a keyword deck's or a rig's).
  read_controls(root, model);
  model.finalize();
  return model;
}

Model load_scenario_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(SourceLocation{path, 0, 0}, "cannot open the scenario file");
  std::stringstream ss;
  ss << f.rdbuf();
  return load_scenario_text(ss.str(), path);
}

}  // namespace legsim
