#include "engine/shell_component.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "engine/mass_scaling.hpp"

namespace legsim {

namespace {

constexpr size_t kShellChunk = 256;

class ShellComponent : public Component {
 public:
  std::string name() const override { return "shells"; }

  void initialize(const Model& m, State& s) override {
    build_blocks(m, s);
    s.enable_rotations();
    if (s.part_added_mass.size() != m.parts.size()) s.part_added_mass.assign(m.parts.size(), 0.0);
    materials_.clear();
    for (const auto& b : s.shell_blocks) {
      const Material& mat = m.materials[b.material];
      materials_.emplace_back(mat,
                              mat.hardening_curve >= 0 ? &m.curves[mat.hardening_curve] : nullptr);
    }
    // Lumped masses: an equal share of rho t A to each node, in (block, element, node) order.
    for (auto& b : s.shell_blocks) {
      const double rho = m.materials[b.material].density;
      const int nn = b.nodes_per_element();
      for (size_t e = 0; e < b.size(); ++e) {
        double px[4], py[4], pz[4];
        gather(s, b, e, px, py, pz);
        const double area = shell_area(px, py, pz, b.triangle);
        if (!(area > 0))
          throw InputError(where_of(m, b.elem_id[e]),
                           fmt::format("shell element {} (part {}) has zero area: check its nodes",
                                       b.elem_id[e], m.parts[b.part].id));
        b.area0[e] = area;
        const double mn = rho * b.thickness0[e] * area / nn;
        for (int k = 0; k < nn; ++k) {
          const int32_t i = b.conn[4 * e + k];
          s.mass0[i] += mn;
          s.mass[i] += mn;
          s.inertia[i] +=
              mn * shell_inertia_per_mass(b.thickness0[e], area, m.materials[b.material].poisson);
        }
        b.dt_stable[e] = shell_stable_timestep(px, py, pz, b.triangle, m.materials[b.material]);
      }
    }
    build_incidence(s);
    scale_masses(m, s);
  }

  void forces(const Model& m, State& s) override {
    ShellKernelArgs a{s.x.data(),  s.y.data(),  s.z.data(),  s.vx.data(), s.vy.data(), s.vz.data(),
                      s.wx.data(), s.wy.data(), s.wz.data(), s.dt_prev,   s.dt_prev2};
    // The element work sums per chunk in the parallel loop, then over the chunks in order: the
    // same bits for any thread count.
    double di = 0, dh = 0;
    for (size_t bi = 0; bi < s.shell_blocks.size(); ++bi) {
      ShellBlock& b = s.shell_blocks[bi];
      const size_t n = b.size(), nchunks = (n + kShellChunk - 1) / kShellChunk;
      chunk_work_.assign(2 * nchunks, 0.0);
#pragma omp parallel for schedule(static) if (nchunks > 1)
      for (size_t c = 0; c < nchunks; ++c) {
        const size_t e0 = c * kShellChunk, e1 = std::min(n, (c + 1) * kShellChunk);
        shell_forces(b, materials_[bi], a, e0, e1, s.shell_force.data());
        double wi = 0, wh = 0;
        for (size_t e = e0; e < e1; ++e) {
          wi += b.d_internal[e];
          wh += b.d_hourglass[e];
          b.hourglass_energy[e] += b.d_hourglass[e];
        }
        chunk_work_[2 * c] = wi;
        chunk_work_[2 * c + 1] = wh;
      }
      double wi = 0, wh = 0;
      for (size_t c = 0; c < nchunks; ++c) {
        wi += chunk_work_[2 * c];
        wh += chunk_work_[2 * c + 1];
      }
      s.part_internal[b.part] += wi;
      s.part_hourglass[b.part] += wh;
      di += wi;
      dh += wh;
    }
    scale_masses(m, s);
    // Gather in fixed (block, element, node) order per node: the same bits for any thread count.
    const size_t nn = nodes_.size();
    const double* f = s.shell_force.data();
#pragma omp parallel for schedule(static) if (nn > 8192)
    for (size_t k = 0; k < nn; ++k) {
      const int32_t i = nodes_[k];
      double g[6] = {0, 0, 0, 0, 0, 0};
      for (int64_t q = start_[k]; q < start_[k + 1]; ++q) {
        const double* sl = f + 6 * slot_[q];
        for (int c = 0; c < 6; ++c) g[c] += sl[c];
      }
      s.ix[i] += g[0];
      s.iy[i] += g[1];
      s.iz[i] += g[2];
      s.mx[i] -= g[3];
      s.my[i] -= g[4];
      s.mz[i] -= g[5];
    }
    s.internal_pending += di;
    s.hourglass_pending += dh;
  }

  StepLimit stable_timestep(const Model& m, const State& s) const override {
    StepLimit lim;
    for (const auto& b : s.shell_blocks)
      for (size_t e = 0; e < b.size(); ++e)
        if (b.dt_stable[e] < lim.dt)
          lim = {b.dt_stable[e], "element", b.elem_id[e], m.parts[b.part].id};
    return lim;
  }

  void summarize(const Model&, const State& s,
                 std::vector<std::pair<std::string, double>>& out) const override {
    size_t eroded = 0;
    for (const auto& b : s.shell_blocks)
      for (uint8_t a : b.alive) eroded += a ? 0 : 1;
    out.emplace_back("shells_eroded", static_cast<double>(eroded));
  }

 private:
  static SourceLocation where_of(const Model& m, int64_t id) {
    for (size_t e = 0; e < m.shells.size(); ++e)
      if (m.shells.id[e] == id && e < m.shells.where.size()) return m.shells.where[e];
    return {};
  }

  static void gather(const State& s, const ShellBlock& b, size_t e, double px[4], double py[4],
                     double pz[4]) {
    for (int k = 0; k < 4; ++k) {
      const int32_t i = b.conn[4 * e + k];
      px[k] = s.x[i];
      py[k] = s.y[i];
      pz[k] = s.z[i];
    }
  }

  // One block per part and shape (quads, triangles), elements in input order.
  void build_blocks(const Model& m, State& s) {
    s.shell_blocks.clear();
    std::vector<int> block_of(2 * m.parts.size(), -1);
    for (size_t e = 0; e < m.shells.size(); ++e) {
      const int p = m.part_index(m.shells.part_id[e]);
      const Part& part = m.parts[p];
      const SourceLocation at = e < m.shells.where.size() ? m.shells.where[e] : part.where;
      const auto& nd = m.shells.nodes[e];
      const bool tri = nd[2] == nd[3];
      if (part.section < 0 || m.sections[part.section].kind != SectionKind::shell)
        throw InputError(
            at, fmt::format("shell element {}: part {} has no shell section (a *SECTION_SHELL, or "
                            "'thickness' in the YAML part)",
                            m.shells.id[e], part.id));
      const Section& sec = m.sections[part.section];
      if (sec.element_formulation != 2 && sec.element_formulation != 4)
        throw InputError(sec.where,
                         fmt::format("shell section {}: ELFORM {} is not implemented; expected 2 "
                                     "(Belytschko-Tsay) or 4 (C0 triangle)",
                                     sec.id, sec.element_formulation));
      const Material& mat = m.materials[part.material];
      // Shells of rigid material are facets of a rigid body: the rigid component moves them.
      if (mat.kind == MaterialKind::rigid) continue;
      if (mat.kind != MaterialKind::elastic && mat.kind != MaterialKind::j2_plastic)
        throw InputError(
            mat.where, fmt::format("material {} ({}) is used by shell part {}: shells take elastic "
                                   "or j2_plastic materials",
                                   mat.id, to_string(mat.kind), part.id));
      if (sec.through_thickness_points < 1 || sec.through_thickness_points > kShellMaxPoints)
        throw InputError(
            sec.where,
            fmt::format("shell section {}: {} through-thickness points; expected 1 to {}", sec.id,
                        sec.through_thickness_points, kShellMaxPoints));
      int& bi = block_of[2 * p + (tri ? 1 : 0)];
      if (bi < 0) {
        bi = static_cast<int>(s.shell_blocks.size());
        ShellBlock b;
        b.part = p;
        b.material = part.material;
        b.hourglass = part.hourglass.value_or(m.controls.hourglass);
        b.triangle = tri;
        b.set_points(sec.through_thickness_points);
        s.shell_blocks.push_back(std::move(b));
      }
      ShellBlock& b = s.shell_blocks[bi];
      b.elem_id.push_back(m.shells.id[e]);
      for (int k = 0; k < 4; ++k) b.conn.push_back(nd[k]);
      const int nn = tri ? 3 : 4;
      double t = 0;
      for (int k = 0; k < nn; ++k) {
        double tk = e < m.shells.thickness.size() ? m.shells.thickness[e][k] : 0.0;
        if (!(tk > 0)) tk = sec.node_thickness[k] > 0 ? sec.node_thickness[k] : sec.thickness;
        t += tk / nn;
      }
      if (!(t > 0))
        throw InputError(at,
                         fmt::format("shell element {}: thickness must be > 0", m.shells.id[e]));
      b.thickness0.push_back(t);
    }
    size_t offset = 0;
    for (auto& b : s.shell_blocks) {
      const std::vector<double> t0 = b.thickness0;
      b.resize_state();
      b.thickness0 = t0;
      b.thickness = t0;
      b.offset = offset;
      offset += b.size();
    }
    s.shell_force.assign(24 * offset, 0.0);
    // Region labels from shell element sets titled "region:<bone>:<name>", numbered as the solids'.
    const auto regions = region_names(m);
    for (const auto& set : m.element_sets) {
      if (set.name.rfind("region:", 0) != 0 || !set.shells) continue;
      const int region = region_id(regions, set.name);
      std::unordered_map<int64_t, bool> members;
      for (int64_t id : set.elements) members[id] = true;
      for (auto& b : s.shell_blocks)
        for (size_t e = 0; e < b.size(); ++e)
          if (members.count(b.elem_id[e])) b.region[e] = region;
    }
  }

  void build_incidence(const State& s) {
    std::vector<int64_t> count(s.nodes(), 0);
    for (const auto& b : s.shell_blocks)
      for (size_t e = 0; e < b.size(); ++e)
        for (int k = 0; k < b.nodes_per_element(); ++k) ++count[b.conn[4 * e + k]];
    std::vector<int64_t> row(s.nodes(), -1);
    nodes_.clear();
    for (size_t i = 0; i < s.nodes(); ++i)
      if (count[i] > 0) {
        row[i] = static_cast<int64_t>(nodes_.size());
        nodes_.push_back(static_cast<int32_t>(i));
      }
    start_.assign(nodes_.size() + 1, 0);
    for (size_t k = 0; k < nodes_.size(); ++k) start_[k + 1] = start_[k] + count[nodes_[k]];
    slot_.assign(start_.back(), 0);
    std::vector<int64_t> fill(start_.begin(), start_.end() - 1);
    for (const auto& b : s.shell_blocks)
      for (size_t e = 0; e < b.size(); ++e)
        for (int k = 0; k < b.nodes_per_element(); ++k)
          slot_[fill[row[b.conn[4 * e + k]]]++] = static_cast<int64_t>(4 * (b.offset + e) + k);
  }

  // Mass scaling of the shells (mass_scaling.hpp); the rotary inertia grows with the mass.
  void scale_masses(const Model& m, State& s) {
    const double target = mass_scaling_target(m);
    if (!(target > 0)) return;
    for (auto& b : s.shell_blocks) {
      const double rho = m.materials[b.material].density;
      const int nn = b.nodes_per_element();
      for (size_t e = 0; e < b.size(); ++e) {
        if (!b.alive[e]) continue;
        double& f = b.mass_factor[e];
        const double dt_phys = b.dt_stable[e] / std::sqrt(f);
        const double added =
            scale_element_mass(dt_phys, rho * b.thickness0[e] * b.area0[e], target, f);
        if (added > 0) {
          const double alpha =
              shell_inertia_per_mass(b.thickness0[e], b.area0[e], m.materials[b.material].poisson);
          for (int k = 0; k < nn; ++k) {
            s.mass[b.conn[4 * e + k]] += added / nn;
            s.inertia[b.conn[4 * e + k]] += alpha * added / nn;
          }
          s.added_mass += added;
          s.part_added_mass[b.part] += added;
          b.dt_stable[e] = dt_phys * std::sqrt(f);
        }
      }
    }
  }

  std::vector<ShellMaterial> materials_;
  std::vector<double> chunk_work_;  // internal and hourglass work per chunk of a block
  std::vector<int32_t> nodes_;      // nodes with shells
  std::vector<int64_t> start_, slot_;
};

}  // namespace

void validate_shells_and_foams(const Model& model) {
  const int nc = static_cast<int>(model.curves.size());
  for (const auto& m : model.materials) {
    if (m.cowper_symonds_c < 0 || (m.cowper_symonds_c > 0 && !(m.cowper_symonds_p > 0)))
      throw InputError(m.where,
                       fmt::format("material {}: Cowper-Symonds needs c >= 0 and p > 0", m.id));
    if (m.kind != MaterialKind::hysteretic_foam && m.kind != MaterialKind::low_density_foam)
      continue;
    if (m.foam_loading_curve >= nc || m.foam_unloading_curve >= nc)
      throw InputError(m.where, fmt::format("material {}: a foam curve does not exist", m.id));
    if (m.foam_loading_curve < 0 && !(m.foam_loading_modulus > 0))
      throw InputError(
          m.where,
          fmt::format("material {}: a foam needs a loading curve or a loading modulus > 0", m.id));
    if (!(m.foam_unloading_scale > 0 && m.foam_unloading_scale <= 1))
      throw InputError(
          m.where, fmt::format("material {}: the unloading scale (HU) must lie in (0, 1]", m.id));
    if (!(m.compaction_strain > 0 && m.compaction_strain < 1))
      throw InputError(m.where,
                       fmt::format("material {}: the compaction strain must lie in (0, 1)", m.id));
    if (m.hysteresis_slope < 0 || m.foam_damping < 0 || !(m.tension_cutoff > 0))
      throw InputError(
          m.where,
          fmt::format("material {}: hysteresis slope and damping must be >= 0, the tension "
                      "cut-off > 0",
                      m.id));
    // The same condition as for the discrete hysteresis laws (discrete/validate.cpp): a stress
    // that moves between the functions more slowly than the unloading function rises would come
    // back above the path it went out on, creating energy each cycle.
    if (m.hysteresis_slope > 0) {
      const double kl = m.foam_loading_curve >= 0 ? model.curves[m.foam_loading_curve].max_slope()
                                                  : m.foam_loading_modulus;
      const double ku = m.foam_unloading_curve >= 0
                            ? model.curves[m.foam_unloading_curve].max_slope()
                            : (m.foam_unloading_modulus > 0 ? m.foam_unloading_modulus
                                                            : m.foam_unloading_scale * kl);
      if (m.hysteresis_slope < ku)
        throw InputError(m.where,
                         fmt::format("material {}: the hysteresis slope ({:.6g} Pa) is below the "
                                     "steepest slope of the unloading function ({:.6g} Pa): every "
                                     "load cycle would create energy; give a slope >= {:.6g} Pa",
                                     m.id, m.hysteresis_slope, ku, ku));
    }
  }
}

std::unique_ptr<Component> make_shell_component(const Model& model) {
  if (model.shells.size() == 0) return nullptr;
  return std::make_unique<ShellComponent>();
}

}  // namespace legsim
