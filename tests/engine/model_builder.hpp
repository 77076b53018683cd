#pragma once
// Small programmatic models for the engine tests (SI units).
#include <cmath>
#include <string>

#include "engine/model.hpp"

namespace legsim::test {

// The one material (id 1), section (id 1) and part (id 1) of a single-part test model.
inline void add_single_part(Model& m, const std::string& name, MaterialKind kind, double E,
                            double nu, double rho, const Section& section) {
  Material mat;
  mat.id = 1;
  mat.kind = kind;
  mat.density = rho;
  mat.youngs = E;
  mat.poisson = nu;
  m.materials.push_back(mat);
  Section s = section;
  s.id = 1;
  m.sections.push_back(s);
  Part p;
  p.id = 1;
  p.name = name;
  p.material_id = 1;
  p.section_id = 1;
  m.parts.push_back(p);
}

// A box of nx x ny x nz hexahedra of one elastic part; nodes numbered from 1 in x-fastest order.
inline Model box_model(Vec3 size, int nx, int ny, int nz, double E, double nu, double rho,
                       MaterialKind kind = MaterialKind::elastic) {
  Model m;
  m.title = "test box";
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i)
        m.nodes.add(static_cast<int64_t>(m.nodes.size()) + 1, size.x * i / nx, size.y * j / ny,
                    size.z * k / nz);
  auto idx = [&](int i, int j, int k) {
    return static_cast<int32_t>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        m.hexes.id.push_back(static_cast<int64_t>(m.hexes.size()) + 1);
        m.hexes.part_id.push_back(1);
        m.hexes.nodes.push_back({idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k),
                                 idx(i, j + 1, k), idx(i, j, k + 1), idx(i + 1, j, k + 1),
                                 idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)});
      }
  add_single_part(m, "box", kind, E, nu, rho, Section{});
  m.controls.end_time = 1.0;
  m.index_nodes();
  return m;
}

inline std::vector<int32_t> nodes_where(const Model& m, auto pred) {
  std::vector<int32_t> out;
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (pred(m.nodes.x[i], m.nodes.y[i], m.nodes.z[i])) out.push_back(static_cast<int32_t>(i));
  return out;
}

inline int add_curve(Model& m, std::vector<double> x, std::vector<double> y) {
  Curve c;
  c.id = static_cast<int64_t>(m.curves.size()) + 1;
  c.x = std::move(x);
  c.y = std::move(y);
  m.curves.push_back(std::move(c));
  return static_cast<int>(m.curves.size()) - 1;
}

// Fixes the `dofs` (Dof bit mask) of the nodes where pred(x, y, z) holds.
inline void fix_where(Model& m, uint8_t dofs, auto pred) {
  NodalConstraint c;
  c.nodes = nodes_where(m, pred);
  c.dofs = dofs;
  m.constraints.push_back(std::move(c));
}

// Drives the nodes where pred(x, y, z) holds at the constant velocity v along `component`
// (0 x, 1 y, 2 z): the crush tests' platen.
inline void push_where(Model& m, int component, double v, auto pred) {
  PrescribedMotion p;
  p.nodes = nodes_where(m, pred);
  p.component = component;
  p.curve = add_curve(m, {0, 1}, {v, v});
  m.prescribed.push_back(std::move(p));
}

}  // namespace legsim::test
