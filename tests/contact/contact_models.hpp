#pragma once
// Programmatic contact models for the tests (SI units): boxes of hexahedra as separate parts.
#include <cmath>
#include <string>
#include "../engine/model_builder.hpp"  // add_curve

#include <gtest/gtest.h>

#include "engine/component.hpp"
#include "engine/model.hpp"
#include "engine/solver.hpp"

namespace legsim::test {

inline void add_material(Model& m, int64_t id, double E, double nu, double rho) {
  Material mat;
  mat.id = id;
  mat.kind = MaterialKind::elastic;
  mat.density = rho;
  mat.youngs = E;
  mat.poisson = nu;
  m.materials.push_back(mat);
}

inline void add_part(Model& m, int64_t id, int64_t material, SectionKind kind = SectionKind::solid,
                     double thickness = 0) {
  Section s;
  s.id = id;
  s.kind = kind;
  s.thickness = thickness;
  if (kind == SectionKind::shell) s.element_formulation = 2;  // Belytschko-Tsay
  m.sections.push_back(s);
  Part p;
  p.id = id;
  p.name = "part" + std::to_string(id);
  p.material_id = material;
  p.section_id = id;
  p.hourglass = HourglassControl{HourglassForm::stiffness, 0.05};
  m.parts.push_back(p);
}

// A box of nx x ny x nz hexahedra of part `part` from `origin`; returns the first node index.
inline int32_t add_box(Model& m, int64_t part, Vec3 origin, Vec3 size, int nx, int ny, int nz) {
  const int32_t first = static_cast<int32_t>(m.nodes.size());
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.nodes.add(static_cast<int64_t>(m.nodes.size()) + 1, origin.x + size.x * i / nx,
                    origin.y + size.y * j / ny, origin.z + size.z * k / nz);
  auto idx = [&](int i, int j, int k) {
    return first + static_cast<int32_t>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        m.hexes.id.push_back(static_cast<int64_t>(m.hexes.size()) + 1);
        m.hexes.part_id.push_back(part);
        m.hexes.nodes.push_back({idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k),
                                 idx(i, j + 1, k), idx(i, j, k + 1), idx(i + 1, j, k + 1),
                                 idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)});
      }
  m.index_nodes();
  return first;
}

inline std::vector<int32_t> part_nodes(const Model& m, int64_t part) {
  std::vector<char> in(m.nodes.size(), 0);
  for (size_t e = 0; e < m.hexes.size(); ++e)
    if (m.hexes.part_id[e] == part)
      for (int32_t i : m.hexes.nodes[e]) in[i] = 1;
  std::vector<int32_t> out;
  for (size_t i = 0; i < in.size(); ++i)
    if (in[i]) out.push_back(static_cast<int32_t>(i));
  return out;
}

inline void fix_nodes(Model& m, const std::vector<int32_t>& nodes) {
  NodalConstraint c;
  c.nodes = nodes;
  c.dofs = dof_x | dof_y | dof_z;
  m.constraints.push_back(c);
}

// A fixed 20 x 20 mm plate of 4 x 4 shells of `part` in z = 0, normals +z; returns its nodes.
inline std::vector<int32_t> add_fixed_plate(Model& m, int64_t part) {
  const int32_t first = static_cast<int32_t>(m.nodes.size());
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      m.nodes.add(1000 + j * 5 + i, -0.01 + 0.005 * i, -0.01 + 0.005 * j, 0.0);
  m.index_nodes();
  std::vector<int32_t> plate;
  for (int k = 0; k < 25; ++k) plate.push_back(first + k);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      m.shells.id.push_back(100 + j * 4 + i);
      m.shells.part_id.push_back(part);
      const int32_t a = first + j * 5 + i;
      m.shells.nodes.push_back({a, a + 1, a + 6, a + 5});
      m.shells.thickness.push_back({0, 0, 0, 0});
    }
  fix_nodes(m, plate);
  return plate;
}

inline ContactDef contact_between(int64_t id, int64_t slave_part, int64_t master_part,
                                  bool two_way) {
  ContactDef d;
  d.id = id;
  d.two_way = two_way;
  d.slave.parts = {slave_part};
  d.master.parts = {master_part};
  return d;
}

inline double channel(const Solver& s, const Model& m, const std::string& name) {
  for (const auto& c : s.channels())
    if (c.name == name) return c.value(m, s.state());
  ADD_FAILURE() << "no channel " << name;
  return 0;
}

inline double summary_item(const Solver& s, const Model& m, const std::string& name) {
  std::vector<std::pair<std::string, double>> items;
  for (const auto& c : s.components()) c->summarize(m, s.state(), items);
  for (const auto& [k, v] : items)
    if (k == name) return v;
  ADD_FAILURE() << "no summary item " << name;
  return 0;
}

// Sum over nodes of m v (the momentum), with the velocity at t(n+1/2).
inline Vec3 momentum(const State& s, const std::vector<int32_t>& nodes) {
  Vec3 p;
  for (int32_t i : nodes) p += s.mass[i] * Vec3{s.vx[i], s.vy[i], s.vz[i]};
  return p;
}

inline Vec3 mean_velocity(const State& s, const std::vector<int32_t>& nodes) {
  Vec3 p;
  double mt = 0;
  for (int32_t i : nodes) {
    p += s.mass[i] * Vec3{s.vx[i], s.vy[i], s.vz[i]};
    mt += s.mass[i];
  }
  return p / mt;
}

}  // namespace legsim::test
