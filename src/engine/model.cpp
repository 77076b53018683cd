#include "engine/model.hpp"

#include <algorithm>

#include "engine/shell_component.hpp"

#include "engine/contact_component.hpp"
#include "engine/rigid_component.hpp"

#include <fmt/format.h>
#include <cmath>

namespace legsim {

namespace {
template <class T>
int find_id(const std::vector<T>& v, int64_t id) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i].id == id) return static_cast<int>(i);
  return -1;
}
}  // namespace

std::vector<std::string> region_names(const Model& m) {
  std::vector<std::string> out;
  for (const auto& set : m.element_sets)
    if (set.name.rfind("region:", 0) == 0 &&
        std::find(out.begin(), out.end(), set.name) == out.end())
      out.push_back(set.name);
  return out;
}

int region_id(const std::vector<std::string>& names, const std::string& set_name) {
  const auto it = std::find(names.begin(), names.end(), set_name);
  return it == names.end() ? 0 : static_cast<int>(it - names.begin()) + 1;
}

int Model::node_index(int64_t id) const {
  auto it = node_map_.find(id);
  return it == node_map_.end() ? -1 : it->second;
}
int Model::part_index(int64_t id) const {
  return find_id(parts, id);
}
int Model::material_index(int64_t id) const {
  return find_id(materials, id);
}
int Model::section_index(int64_t id) const {
  return find_id(sections, id);
}
int Model::curve_index(int64_t id) const {
  return find_id(curves, id);
}
int Model::node_set_index(int64_t id) const {
  return find_id(node_sets, id);
}
int Model::part_set_index(int64_t id) const {
  return find_id(part_sets, id);
}

void Model::index_nodes() {
  node_map_.clear();
  node_map_.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    auto [it, fresh] = node_map_.emplace(nodes.id[i], static_cast<int32_t>(i));
    if (!fresh) throw InputError(fmt::format("node id {} is defined twice", nodes.id[i]));
  }
}

void Model::finalize() {
  index_nodes();
  for (const auto& m : materials) {
    if (!(m.density > 0))
      throw InputError(m.where,
                       fmt::format("material {}: density must be > 0 (got {})", m.id, m.density));
    if (m.kind == MaterialKind::rigid) continue;
    if (!(m.youngs > 0))
      throw InputError(m.where, fmt::format("material {}: Young's modulus must be > 0 (got {})",
                                            m.id, m.youngs));
    if (!(m.poisson > -1.0 && m.poisson < 0.5))
      throw InputError(
          m.where, fmt::format("material {}: Poisson's ratio must lie in (-1, 0.5) (got {})", m.id,
                               m.poisson));
    if (m.kind == MaterialKind::j2_plastic) {
      if (!(m.yield_stress > 0) && m.hardening_curve < 0)
        throw InputError(m.where, fmt::format("material {}: yield stress must be > 0 (got {})",
                                              m.id, m.yield_stress));
      if (m.tangent_modulus < 0 || m.tangent_modulus >= m.youngs)
        throw InputError(
            m.where, fmt::format("material {}: tangent modulus must lie in [0, E) (got {})", m.id,
                                 m.tangent_modulus));
      if (m.hardening_curve >= static_cast<int>(curves.size()))
        throw InputError(m.where, fmt::format("material {}: hardening curve does not exist", m.id));
    }
    if (m.failure_strain < 0)
      throw InputError(m.where, fmt::format("material {}: failure strain must be >= 0", m.id));
  }
  for (const auto& c : curves) {
    const std::string why = c.validate();
    if (!why.empty()) throw InputError(fmt::format("curve {}: {}", c.id, why));
  }
  for (auto& p : parts) {
    p.material = material_index(p.material_id);
    if (p.material < 0)
      throw InputError(p.where,
                       fmt::format("part {}: material {} is not defined", p.id, p.material_id));
    p.section = section_index(p.section_id);
    if (p.section < 0 && materials[p.material].kind != MaterialKind::rigid)
      throw InputError(p.where,
                       fmt::format("part {}: section {} is not defined", p.id, p.section_id));
  }
  std::vector<bool> checked(parts.size(), false);
  for (size_t e = 0; e < hexes.size(); ++e) {
    const int p = part_index(hexes.part_id[e]);
    if (p < 0)
      throw InputError(
          e < hexes.where.size() ? hexes.where[e] : SourceLocation{},
          fmt::format("solid element {}: part {} is not defined", hexes.id[e], hexes.part_id[e]));
    if (checked[p] || parts[p].section < 0) continue;
    checked[p] = true;
    // Solid formulations: 1, the one-point hexahedron; 2, fully integrated, for the foams (fe/
    // foam_full.cpp), whose zero Poisson's ratio needs no selective reduction.
    const Section& sec = sections[parts[p].section];
    const Material& mat = materials[parts[p].material];
    if (sec.kind != SectionKind::solid) continue;
    if (sec.element_formulation != 1 && sec.element_formulation != 2)
      throw InputError(sec.where,
                       fmt::format("section {}: solid element formulation {} is not available "
                                   "(1: one-point hexahedron, 2: fully integrated, foams only)",
                                   sec.id, sec.element_formulation));
    if (sec.element_formulation == 2 && mat.kind != MaterialKind::hysteretic_foam &&
        mat.kind != MaterialKind::low_density_foam && mat.kind != MaterialKind::rigid)
      throw InputError(sec.where,
                       fmt::format("section {}: the fully integrated solid (ELFORM 2) is available "
                                   "for foam materials only, and part {} uses material {}",
                                   sec.id, parts[p].id, mat.id));
  }
  for (size_t e = 0; e < shells.size(); ++e) {
    if (part_index(shells.part_id[e]) < 0)
      throw InputError(
          e < shells.where.size() ? shells.where[e] : SourceLocation{},
          fmt::format("shell element {}: part {} is not defined", shells.id[e], shells.part_id[e]));
  }
  for (const auto& pm : prescribed)
    if (pm.curve < 0 || pm.curve >= static_cast<int>(curves.size()))
      throw InputError("prescribed motion refers to a curve that is not defined");
  for (const auto& l : loads)
    if (l.curve < 0 || l.curve >= static_cast<int>(curves.size()))
      throw InputError("nodal load refers to a curve that is not defined");
  for (auto& w : rigid_walls) {
    const double n = norm(w.normal);
    if (!(n > 0)) throw InputError(fmt::format("rigid wall {}: the normal has zero length", w.id));
    w.normal = w.normal / n;
    if (w.friction < 0) throw InputError(fmt::format("rigid wall {}: friction must be >= 0", w.id));
  }
  finalize_rigid(*this);  // before contacts: bodies add reference nodes and surfaces
  finalize_contacts(*this);
  if (!(controls.end_time > 0))
    throw InputError("the end time must be > 0 (controls.end_time or *CONTROL_TERMINATION)");
  if (!(controls.timestep_scale > 0 && controls.timestep_scale <= 1.0))
    throw InputError(fmt::format("the time-step scale factor must lie in (0, 1] (got {})",
                                 controls.timestep_scale));
  if (output.history_interval <= 0) output.history_interval = controls.end_time / 1000.0;
  if (output.field_interval <= 0) output.field_interval = controls.end_time / 20.0;
  if (output.energy_interval <= 0) output.energy_interval = output.history_interval;
  validate_shells_and_foams(*this);
  validate_discrete(discrete, curves, nodes.size());
  validate_sensors(sensors, *this);
}

}  // namespace legsim
