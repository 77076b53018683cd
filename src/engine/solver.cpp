#include "engine/solver.hpp"

#include "engine/component.hpp"
#include "fe/foam.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace legsim {

namespace {
constexpr size_t kChunk = 4096;  // fixed reduction chunk: sums do not depend on the thread count
// Below these sizes a parallel region costs more than it saves.
constexpr size_t kParallelNodes = 8192;
// Solid elements per task of the element loop: large enough that dealing the tasks out costs
// nothing, small enough that two threads finish within a task of each other.
constexpr size_t kHexTask = 128;

// Sum of term(i) over [0, n) in fixed chunks: the same bits for any thread count. Chunk sums go to
// a stack buffer for small n (no allocation in the time loop) and a vector beyond.
template <class F>
double chunked_sum(size_t n, F&& term) {
  const size_t nchunks = (n + kChunk - 1) / kChunk;
  double stack_part[256];
  std::vector<double> heap_part;
  double* part = stack_part;
  if (nchunks > 256) {
    heap_part.resize(nchunks);
    part = heap_part.data();
  }
#pragma omp parallel for schedule(static) if (nchunks > 1)
  for (size_t c = 0; c < nchunks; ++c) {
    double s = 0;
    const size_t end = std::min(n, (c + 1) * kChunk);
    for (size_t i = c * kChunk; i < end; ++i) s += term(i);
    part[c] = s;
  }
  double s = 0;
  for (size_t c = 0; c < nchunks; ++c) s += part[c];
  return s;
}
}  // namespace

Solver::Solver(const Model& model) : model_(model) {
  State& s = state_;
  const size_t n = model.nodes.size();
  s.x = model.nodes.x;
  s.y = model.nodes.y;
  s.z = model.nodes.z;
  for (auto* v : {&s.vx,    &s.vy,    &s.vz,    &s.ax,    &s.ay,    &s.az,    &s.fx,   &s.fy,
                  &s.fz,    &s.ix,    &s.iy,    &s.iz,    &s.cx,    &s.cy,    &s.cz,   &s.mass,
                  &s.mass0, &vpre_x_, &vpre_y_, &vpre_z_, &vold_x_, &vold_y_, &vold_z_})
    v->assign(n, 0.0);
  s.fixed.assign(n, 0);
  for (const auto& c : model.constraints)
    for (int32_t i : c.nodes) s.fixed[i] |= c.dofs;
  s.wall_force.assign(model.rigid_walls.size(), Vec3{});
  s.part_internal.assign(model.parts.size(), 0.0);
  s.part_hourglass.assign(model.parts.size(), 0.0);
  build_blocks();
  // Solid element work in tasks of a fixed size over all blocks, dealt out round-robin: element
  // costs differ (a crushed foam takes more eigen-sweeps, blocks differ in kind and size), and each
  // task writes only its own elements' slots, so the bits do not depend on who computes what.
  for (size_t bi = 0; bi < s.hex_blocks.size(); ++bi)
    for (size_t e = 0; e < s.hex_blocks[bi].size(); e += kHexTask)
      hex_tasks_.push_back({bi, e, std::min(s.hex_blocks[bi].size(), e + kHexTask)});
  hex_task_inverted_.assign(hex_tasks_.size(), -1);
  compute_masses();
  components_ = make_components(model);
  s.stage_seconds = {{"solid elements", 0.0}, {"nodal update", 0.0}, {"outputs", 0.0}};
  for (const auto& c : components_) s.stage_seconds.emplace_back(c->name(), 0.0);
  for (auto& c : components_) c->initialize(model, s);
  rebase_foam_references();
  apply_initial_conditions();
  add_default_channels();
  for (auto& c : components_) c->add_channels(model, channels_);
  add_derived_channels();
}

void Solver::add_derived_channels() {
  for (const auto& d : model_.output.derived) {
    std::vector<std::pair<size_t, double>> terms;
    for (const auto& [name, coef] : d.terms) {
      size_t k = 0;
      while (k < channels_.size() && channels_[k].name != name) ++k;
      if (k == channels_.size())
        throw InputError(
            fmt::format("derived channel '{}': channel '{}' does not exist", d.name, name));
      terms.emplace_back(k, coef);
    }
    // Copies of the terms' value functions: later additions to channels_ cannot invalidate them.
    std::vector<std::pair<std::function<double(const Model&, const State&)>, double>> fns;
    for (const auto& [k, coef] : terms) fns.emplace_back(channels_[k].value, coef);
    Channel c{d.name, d.unit, d.convention, [fns](const Model& m, const State& s) {
                double v = 0;
                for (const auto& [f, coef] : fns) v += coef * f(m, s);
                return v;
              }};
    c.cfc = d.cfc;
    channels_.push_back(std::move(c));
  }
}

Solver::~Solver() = default;

void Solver::build_blocks() {
  State& s = state_;
  const Model& m = model_;
  // One block per part, elements in input order: homogeneous material and hourglass control.
  std::vector<int> block_of_part(m.parts.size(), -1);
  for (size_t e = 0; e < m.hexes.size(); ++e) {
    const int p = m.part_index(m.hexes.part_id[e]);
    // Elements of rigid parts have no mechanics of their own: they move with their rigid body
    // (rigid_component.cpp), which also takes their mass.
    if (m.materials[m.parts[p].material].kind == MaterialKind::rigid) continue;
    if (block_of_part[p] < 0) {
      block_of_part[p] = static_cast<int>(s.hex_blocks.size());
      HexBlock b;
      b.part = p;
      b.material = m.parts[p].material;
      b.hourglass = m.parts[p].hourglass.value_or(m.controls.hourglass);
      const int sec = m.parts[p].section;
      b.full_integration = sec >= 0 && m.sections[sec].element_formulation == 2;
      s.hex_blocks.push_back(std::move(b));
    }
    HexBlock& b = s.hex_blocks[block_of_part[p]];
    b.elem_id.push_back(m.hexes.id[e]);
    for (int k = 0; k < 8; ++k) b.conn.push_back(m.hexes.nodes[e][k]);
  }
  // Region labels from element sets titled "region:<bone>:<name>" (see region_names).
  const auto regions = region_names(m);
  for (const auto& set : m.element_sets) {
    if (set.shells || set.name.rfind("region:", 0) != 0) continue;
    const int region = region_id(regions, set.name);
    std::unordered_map<int64_t, bool> members;
    for (int64_t id : set.elements) members[id] = true;
    for (auto& b : s.hex_blocks) {
      b.region.resize(b.size(), 0);
      for (size_t e = 0; e < b.size(); ++e)
        if (members.count(b.elem_id[e])) b.region[e] = region;
    }
  }
  size_t offset = 0;
  hex_materials_.clear();
  for (auto& b : s.hex_blocks) {
    b.offset = offset;
    offset += b.size();
    b.resize_state();
    const Material& mat = m.materials[b.material];
    hex_materials_.push_back(hex_material(m, mat));
    if (is_foam(mat.kind)) foam_prepare(b, m.nodes.x.data(), m.nodes.y.data(), m.nodes.z.data());
  }
  s.hex_force.assign(24 * offset, 0.0);
  // Incidence in (block, element, local node) order: the assembly sums in that fixed order.
  const size_t n = s.nodes();
  s.hex_incidence.start.assign(n + 1, 0);
  for (const auto& b : s.hex_blocks)
    for (int32_t k : b.conn) ++s.hex_incidence.start[k + 1];
  for (size_t i = 0; i < n; ++i) s.hex_incidence.start[i + 1] += s.hex_incidence.start[i];
  s.hex_incidence.slots.assign(s.hex_incidence.start[n], 0);
  std::vector<int64_t> fill(s.hex_incidence.start.begin(), s.hex_incidence.start.end() - 1);
  for (const auto& b : s.hex_blocks)
    for (size_t e = 0; e < b.size(); ++e)
      for (int k = 0; k < 8; ++k)
        s.hex_incidence.slots[fill[b.conn[8 * e + k]]++] =
            static_cast<int64_t>(8 * (b.offset + e) + k);
}

namespace {
// The exact volume of solid e of block b at the state's positions.
double current_volume(const HexBlock& b, size_t e, const State& s) {
  double xe[8], ye[8], ze[8];
  for (int k = 0; k < 8; ++k) {
    const int32_t i = b.conn[8 * e + k];
    xe[k] = s.x[i];
    ye[k] = s.y[i];
    ze[k] = s.z[i];
  }
  return hex_volume_exact(xe, ye, ze);
}
}  // namespace

void Solver::compute_masses() {
  State& s = state_;
  for (auto& b : s.hex_blocks) {
    const double rho = model_.materials[b.material].density;
    for (size_t e = 0; e < b.size(); ++e) {
      const double v = current_volume(b, e, s);
      if (!(v > 0))
        throw InputError(
            fmt::format("solid element {} (part {}) has a non-positive volume ({:.3e} m^3): "
                        "check its node order",
                        b.elem_id[e], model_.parts[b.part].id, v));
      b.volume0[e] = b.volume[e] = v;
      // Lumped mass: an eighth of the element's mass to each node, in fixed order.
      for (int k = 0; k < 8; ++k) s.mass0[b.conn[8 * e + k]] += rho * v / 8.0;
    }
  }
  s.mass = s.mass0;
}

// Contact moves the nodes of initial penetrations out (contact_component.cpp). The total-
// Lagrangian foams measure their strain from a reference shape: it is the moved mesh's, or the
// move is a strain whose energy the balance never booked (at level 1, 19 um moves of two talus
// nodes released 36 uJ, which stopped uva-5d on its energy ratio). The rate-form solids hold no
// strain from a move; their masses and volumes stay those of the input mesh.
void Solver::rebase_foam_references() {
  State& s = state_;
  const Model& m = model_;
  for (auto& b : s.hex_blocks) {
    if (!is_foam(m.materials[b.material].kind)) continue;
    bool moved = false;
    for (int32_t k : b.conn)
      moved = moved || s.x[k] != m.nodes.x[k] || s.y[k] != m.nodes.y[k] || s.z[k] != m.nodes.z[k];
    if (!moved) continue;
    for (size_t e = 0; e < b.size(); ++e) {
      const double v = current_volume(b, e, s);
      if (!(v > 0))
        throw InputError(fmt::format(
            "solid element {} (part {}) is inverted ({:.3e} m^3) by the removal of initial "
            "penetrations: move the parts apart or set the contact's initial_penetration: ignore",
            b.elem_id[e], m.parts[b.part].id, v));
      b.volume0[e] = b.volume[e] = v;
    }
    foam_prepare(b, s.x.data(), s.y.data(), s.z.data());
  }
}

void Solver::apply_initial_conditions() {
  State& s = state_;
  auto set_v = [&](int32_t i, const InitialVelocity& iv) {
    const Vec3 r = Vec3{s.x[i], s.y[i], s.z[i]} - iv.centre;
    const Vec3 v = iv.velocity + cross(iv.angular_velocity, r);
    s.vx[i] = v.x;
    s.vy[i] = v.y;
    s.vz[i] = v.z;
  };
  for (const auto& iv : model_.initial_velocities) {
    if (iv.all)
      for (size_t i = 0; i < s.nodes(); ++i) set_v(static_cast<int32_t>(i), iv);
    else
      for (int32_t i : iv.nodes) set_v(i, iv);
  }
  for (size_t i = 0; i < s.nodes(); ++i) {
    if (s.fixed[i] & dof_x) s.vx[i] = 0;
    if (s.fixed[i] & dof_y) s.vy[i] = 0;
    if (s.fixed[i] & dof_z) s.vz[i] = 0;
  }
  s.energy.kinetic = chunked_sum(s.nodes(), [&](size_t i) {
    return 0.5 * s.mass[i] * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  });
  // Kinetic energy that components hold outside the nodes (rigid bodies): the ratio starts at 1.
  for (const auto& c : components_) s.energy.kinetic += c->kinetic_energy(model_, s);
  // Energy stored at the start (pretensioned elements) counts as initial internal energy.
  s.energy.internal = s.internal_pending;
  s.energy.initial_total = s.energy.kinetic + s.energy.internal;
}

void Solver::add_default_channels() {
  const char* axes[3] = {"x", "y", "z"};
  for (int32_t i : model_.output.history_nodes) {
    const int64_t id = model_.nodes.id[i];
    for (int c = 0; c < 3; ++c) {
      add_channel({fmt::format("node{}_d{}", id, axes[c]), "m", "global axes",
                   [i, c](const Model& m, const State& s) {
                     const double* now[3] = {s.x.data(), s.y.data(), s.z.data()};
                     const double* ref[3] = {m.nodes.x.data(), m.nodes.y.data(), m.nodes.z.data()};
                     return now[c][i] - ref[c][i];
                   }});
    }
    for (int c = 0; c < 3; ++c) {
      // The velocity of the last update, t(n-1/2) (as LS-DYNA writes it): it honours the
      // constraints and walls, which an extrapolation with a(n) would not.
      add_channel({fmt::format("node{}_v{}", id, axes[c]), "m/s", "global axes",
                   [i, c](const Model&, const State& s) {
                     const double* v[3] = {s.vx.data(), s.vy.data(), s.vz.data()};
                     return v[c][i];
                   }});
    }
    for (int c = 0; c < 3; ++c) {
      add_channel({fmt::format("node{}_a{}", id, axes[c]), "m/s^2", "global axes",
                   [i, c](const Model&, const State& s) {
                     const double* a[3] = {s.ax.data(), s.ay.data(), s.az.data()};
                     return a[c][i];
                   }});
    }
  }
  for (size_t w = 0; w < model_.rigid_walls.size(); ++w) {
    const int64_t id = model_.rigid_walls[w].id;
    for (int c = 0; c < 3; ++c)
      add_channel({fmt::format("wall{}_F{}", id, axes[c]), "N",
                   "force of the nodes on the wall, global axes",
                   [w, c](const Model&, const State& s) { return s.wall_force[w][c]; }});
    add_channel({fmt::format("wall{}_Fn", id), "N", "normal force, pushing the wall positive",
                 [w](const Model& m, const State& s) {
                   return -dot(s.wall_force[w], m.rigid_walls[w].normal);
                 }});
  }
}

HexMaterial hex_material(const Model& m, const Material& mat) {
  HexMaterial hm;
  hm.mat = &mat;
  hm.hardening = mat.hardening_curve >= 0 ? &m.curves[mat.hardening_curve] : nullptr;
  // Foam curves (fe/foam.hpp).
  if (mat.foam_loading_curve >= 0) hm.foam_loading = &m.curves[mat.foam_loading_curve];
  if (mat.foam_unloading_curve >= 0) hm.foam_unloading = &m.curves[mat.foam_unloading_curve];
  return hm;
}

HexKernelArgs hex_kernel_args(const Model& m, const State& s) {
  HexKernelArgs a{s.x.data(),
                  s.y.data(),
                  s.z.data(),
                  s.vx.data(),
                  s.vy.data(),
                  s.vz.data(),
                  s.dt_prev,
                  s.dt_prev2,
                  m.controls.bulk_viscosity_q1,
                  m.controls.bulk_viscosity_q2};
  a.x0 = m.nodes.x.data();
  a.y0 = m.nodes.y.data();
  a.z0 = m.nodes.z.data();
  return a;
}

void Solver::element_forces() {
  State& s = state_;
  const HexKernelArgs args = hex_kernel_args(model_, s);
  const size_t nt = hex_tasks_.size();
#pragma omp parallel for schedule(static, 1) if (nt > 1)
  for (size_t t = 0; t < nt; ++t) {
    const HexTask& k = hex_tasks_[t];
    hex_task_inverted_[t] = hex_forces(s.hex_blocks[k.block], hex_materials_[k.block], args,
                                       k.begin, k.end, s.hex_force.data())
                                .inverted;
  }
  // The first inverted element in block order, the lowest index of its block (tasks of a block
  // are contiguous).
  for (size_t t = 0; t < nt; ++t) {
    if (hex_task_inverted_[t] < 0) continue;
    const size_t bi = hex_tasks_[t].block;
    int64_t inverted = hex_task_inverted_[t];
    for (size_t u = t + 1; u < nt && hex_tasks_[u].block == bi; ++u)
      if (hex_task_inverted_[u] >= 0) inverted = std::min(inverted, hex_task_inverted_[u]);
    const HexBlock& b = s.hex_blocks[bi];
    FailureInfo f;
    f.what = "inverted_element";
    f.element = b.elem_id[inverted];
    f.part = model_.parts[b.part].id;
    f.reason = fmt::format("solid element {} of part {} inverted (negative volume) at t = {:.6e} s",
                           f.element, f.part, s.time);
    fail(f);
  }
}

void Solver::external_forces() {
  State& s = state_;
  const Vec3 g = model_.controls.gravity;
  const size_t n = s.nodes();
#pragma omp parallel for schedule(static) if (n > kParallelNodes)
  for (size_t i = 0; i < n; ++i) {
    s.fx[i] = s.mass0[i] * g.x;
    s.fy[i] = s.mass0[i] * g.y;
    s.fz[i] = s.mass0[i] * g.z;
    s.ix[i] = s.iy[i] = s.iz[i] = 0;
    s.cx[i] = s.cy[i] = s.cz[i] = 0;
    if (s.rotations) s.mx[i] = s.my[i] = s.mz[i] = 0;
  }
  for (const auto& l : model_.loads) {
    const double f = l.scale * model_.curves[l.curve].eval(s.time);
    for (int32_t i : l.nodes) {
      s.fx[i] += f * l.direction.x;
      s.fy[i] += f * l.direction.y;
      s.fz[i] += f * l.direction.z;
    }
  }
}

void Solver::compute_forces() {
  State& s = state_;
  element_forces();
  lap(stage_solids);
  external_forces();
  lap(stage_nodal);
  for (size_t k = 0; k < components_.size(); ++k) {
    components_[k]->forces(model_, s);
    lap(stage_components + k);
  }
  // Assembly: gather each node's element forces in fixed order; a = (f_ext - f_int) / m.
  const size_t n = s.nodes();
  const auto& inc = s.hex_incidence;
  const double* f = s.hex_force.data();
  const size_t nchunks = (n + kChunk - 1) / kChunk;
  constexpr size_t kAhead = 8;
  int bad = 0;
#pragma omp parallel for schedule(static) if (nchunks > 1) reduction(| : bad)
  for (size_t ch = 0; ch < nchunks; ++ch) {
    const size_t end = std::min(n, (ch + 1) * kChunk);
    for (size_t i = ch * kChunk; i < end; ++i) {
      // The slots are scattered over the force array: ask for those of a node ahead.
      if (i + kAhead < n)
        for (int64_t k = inc.start[i + kAhead]; k < inc.start[i + kAhead + 1]; ++k)
          __builtin_prefetch(f + 3 * inc.slots[k]);
      double gx = 0, gy = 0, gz = 0;
      for (int64_t k = inc.start[i]; k < inc.start[i + 1]; ++k) {
        const int64_t slot = inc.slots[k];
        gx += f[3 * slot];
        gy += f[3 * slot + 1];
        gz += f[3 * slot + 2];
      }
      const double m = s.mass[i];
      if (m > 0) {
        s.ax[i] = (s.fx[i] + s.cx[i] - gx - s.ix[i]) / m;
        s.ay[i] = (s.fy[i] + s.cy[i] - gy - s.iy[i]) / m;
        s.az[i] = (s.fz[i] + s.cz[i] - gz - s.iz[i]) / m;
      } else {
        s.ax[i] = s.ay[i] = s.az[i] = 0;  // a node of no element carries nothing
      }
      if (!std::isfinite(s.ax[i] + s.ay[i] + s.az[i])) bad = 1;
    }
  }
  if (bad) {
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.ax[i] + s.ay[i] + s.az[i])) {
        FailureInfo fi;
        fi.what = "nan";
        fi.node = model_.nodes.id[i];
        fi.reason = fmt::format(
            "the acceleration of node {} is not a finite number at t = {:.6e} s "
            "(cycle {})",
            fi.node, s.time, s.cycle);
        fail(fi);
      }
    }
  }
  stable_timestep();
  forces_ready_ = true;
  lap(stage_nodal);
}

std::string step_control_text(const State& s) {
  const StepLimit& c = s.dt_control;
  if (c.id < 0) return "no element (no stiffness limits the step)";
  std::string t = fmt::format("{} {}", c.what, c.id);
  if (c.part >= 0) t += fmt::format(" of part {}", c.part);
  return t;
}

void Solver::stable_timestep() {
  State& s = state_;
  StepLimit lim{1e30, "element", -1, -1};
  for (const auto& b : s.hex_blocks) {
    for (size_t e = 0; e < b.size(); ++e) {
      if (b.dt_stable[e] < lim.dt)
        lim = {b.dt_stable[e], "element", b.elem_id[e], model_.parts[b.part].id};
    }
  }
  for (const auto& c : components_) {
    const StepLimit cl = c->stable_timestep(model_, s);
    if (cl.dt < lim.dt) lim = cl;
  }
  const double dtmin = lim.dt;
  const Controls& ctl = model_.controls;
  const double estimate = dtmin * ctl.timestep_scale;
  // The step is held, not recomputed from the state every cycle. A step that follows the
  // smallest elements breathes with their vibration, and a step varying in phase with a
  // vibration pumps energy into it: central differences keep the energy for a constant step
  // (Hairer, Lubich & Wanner, Acta Numerica 12, 2003, section 4). Measured: a vibrating fibula
  // lid gained 38 % in 17.5 ms. With mass scaling the step is held at its target (LS-DYNA
  // DT2MS < 0); below it, or without mass scaling, within a band of the estimate: it still falls
  // at once when the estimate does, so stability never waits on the hold.
  const double target = ctl.mass_scaling_dt > 0 ? ctl.mass_scaling_dt : 1e300;
  const double band = ctl.timestep_hold;
  double dt = s.dt_held;
  if (estimate >= target * (1 - 1e-9))  // an element scaled to the target meets it to rounding
    dt = target;
  else if (s.cycle == 0 || !(band > 0))
    dt = estimate;
  else if (estimate < s.dt_held || estimate > s.dt_held * (1 + band))
    dt = estimate * (1 - 0.5 * band);
  s.dt_held = dt;
  if (ctl.max_timestep > 0) dt = std::min(dt, ctl.max_timestep);
  if (s.cycle == 0 && ctl.initial_timestep > 0) dt = std::min(dt, ctl.initial_timestep);
  if (dtmin >= 1e30) dt = ctl.max_timestep > 0 ? ctl.max_timestep : ctl.end_time / 1000;
  s.dt = dt;
  s.dt_control = lim;
  if (s.cycle == 0) s.dt_initial = dt;
  if (dt < s.dt_min) {
    s.dt_min = dt;
    s.dt_min_control = lim;
  }
  if (s.cycle > 0 && dt < model_.controls.min_timestep_ratio * s.dt_initial) {
    FailureInfo f;
    f.what = "timestep_collapse";
    if (std::string_view(lim.what) == "element") f.element = lim.id;
    if (std::string_view(lim.what) == "node") f.node = lim.id;
    f.part = lim.part;
    f.reason = fmt::format(
        "the time step collapsed to {:.3e} s (initial {:.3e} s), controlled by {}, at t = "
        "{:.6e} s",
        dt, s.dt_initial, step_control_text(s), s.time);
    fail(f);
  }
}

void Solver::update_velocities() {
  State& s = state_;
  const size_t n = s.nodes();
  const double dta = 0.5 * (s.dt_prev + s.dt);
  const double dfac = model_.controls.mass_damping_curve >= 0
                          ? model_.curves[model_.controls.mass_damping_curve].eval(s.time)
                          : 1.0;
  const double c = 0.5 * model_.controls.mass_damping * dfac * dta;
  std::vector<double>&old_x = vold_x_, &old_y = vold_y_, &old_z = vold_z_;
  // Free update with mass-proportional damping (trapezoidal in the damping force).
#pragma omp parallel for schedule(static) if (n > kParallelNodes)
  for (size_t i = 0; i < n; ++i) {
    old_x[i] = s.vx[i];
    old_y[i] = s.vy[i];
    old_z[i] = s.vz[i];
    s.vx[i] = ((1 - c) * s.vx[i] + dta * s.ax[i]) / (1 + c);
    s.vy[i] = ((1 - c) * s.vy[i] + dta * s.ay[i]) / (1 + c);
    s.vz[i] = ((1 - c) * s.vz[i] + dta * s.az[i]) / (1 + c);
  }
  // Stationary rigid walls: a node that would pass behind the plane is stopped on it; friction
  // limits the tangential velocity change by mu times the normal one (Coulomb).
  double wall_work = 0;
  for (size_t w = 0; w < model_.rigid_walls.size(); ++w) {
    const RigidWall& rw = model_.rigid_walls[w];
    Vec3 fw{};
    auto touch = [&](size_t i) {
      const Vec3 p{s.x[i], s.y[i], s.z[i]};
      Vec3 v{s.vx[i], s.vy[i], s.vz[i]};
      const double gap = dot(p - rw.point, rw.normal);
      if (gap < -1e-12 * (1 + norm(p))) return;  // already behind: not this wall's node
      const double vn = dot(v, rw.normal);
      const double vn_allowed = -gap / s.dt;
      if (vn >= vn_allowed) return;
      const double dvn = vn_allowed - vn;
      Vec3 vt = v - vn * rw.normal;
      const double vt_norm = norm(vt);
      Vec3 dv = dvn * rw.normal;
      if (rw.friction > 0 && vt_norm > 0)
        dv -= (std::min(vt_norm, rw.friction * dvn) / vt_norm) * vt;
      const Vec3 vnew = v + dv;
      const Vec3 vold{old_x[i], old_y[i], old_z[i]};
      wall_work += s.mass[i] * dot(dv, 0.5 * (vold + vnew));
      fw -= (s.mass[i] / dta) * dv;
      s.vx[i] = vnew.x;
      s.vy[i] = vnew.y;
      s.vz[i] = vnew.z;
    };
    if (rw.nodes.empty())
      for (size_t i = 0; i < n; ++i) touch(i);
    else
      for (int32_t i : rw.nodes) touch(static_cast<size_t>(i));
    s.wall_force[w] = fw;
  }
  s.energy.rigidwall -= wall_work;
  // Rotational degrees of freedom: free update with the lumped rotary inertia.
  if (s.rotations) {
    old_wx_.resize(n);
    old_wy_.resize(n);
    old_wz_.resize(n);
#pragma omp parallel for schedule(static) if (n > kParallelNodes)
    for (size_t i = 0; i < n; ++i) {
      old_wx_[i] = s.wx[i];
      old_wy_[i] = s.wy[i];
      old_wz_[i] = s.wz[i];
      if (s.inertia[i] <= 0) continue;
      s.wx[i] += dta * s.mx[i] / s.inertia[i];
      s.wy[i] += dta * s.my[i] / s.inertia[i];
      s.wz[i] += dta * s.mz[i] / s.inertia[i];
    }
  }
  lap(stage_nodal);
  for (size_t k = 0; k < components_.size(); ++k) {
    components_[k]->constrain_velocities(model_, s, dta);
    lap(stage_components + k);
  }
#pragma omp parallel for schedule(static) if (n > kParallelNodes)
  for (size_t i = 0; i < n; ++i) {
    vpre_x_[i] = s.vx[i];
    vpre_y_[i] = s.vy[i];
    vpre_z_[i] = s.vz[i];
  }
  // Prescribed motion, then fixed degrees of freedom.
  const double t_half = s.time + 0.5 * s.dt, t_next = s.time + s.dt;
  for (const auto& pm : model_.prescribed) {
    if (t_next < pm.birth || s.time > pm.death) continue;
    const Curve& cv = model_.curves[pm.curve];
    double* v = pm.component == 0 ? s.vx.data() : (pm.component == 1 ? s.vy.data() : s.vz.data());
    const double* x =
        pm.component == 0 ? s.x.data() : (pm.component == 1 ? s.y.data() : s.z.data());
    const double* x0 = pm.component == 0
                           ? model_.nodes.x.data()
                           : (pm.component == 1 ? model_.nodes.y.data() : model_.nodes.z.data());
    const double* vold =
        pm.component == 0 ? old_x.data() : (pm.component == 1 ? old_y.data() : old_z.data());
    for (int32_t i : pm.nodes) {
      switch (pm.kind) {
        case MotionKind::velocity:
          v[i] = pm.scale * cv.eval(t_half);
          break;
        case MotionKind::displacement:
          v[i] = (pm.scale * cv.eval(t_next) - (x[i] - x0[i])) / s.dt;
          break;
        case MotionKind::acceleration:
          v[i] = vold[i] + dta * pm.scale * cv.eval(s.time);
          break;
      }
    }
  }
#pragma omp parallel for schedule(static) if (n > kParallelNodes)
  for (size_t i = 0; i < n; ++i) {
    const uint8_t f = s.fixed[i];
    if (f & dof_x) s.vx[i] = 0;
    if (f & dof_y) s.vy[i] = 0;
    if (f & dof_z) s.vz[i] = 0;
    if (s.rotations) {
      if (f & dof_rx) s.wx[i] = 0;
      if (f & dof_ry) s.wy[i] = 0;
      if (f & dof_rz) s.wz[i] = 0;
    }
  }
  // Energy over the step, with the step-average velocity (v(n-1/2) + v(n+1/2)) / 2, so that the
  // kinetic energy change equals the work of all forces.
  const double dampc = model_.controls.mass_damping * dfac;
  double ext = 0, damp = 0, ke = 0;
  {
    const size_t nchunks = (n + kChunk - 1) / kChunk;
    energy_scratch_.resize(3 * nchunks);  // grows once, then reused
    double *pe = energy_scratch_.data(), *pd = pe + nchunks, *pk = pd + nchunks;
#pragma omp parallel for schedule(static) if (nchunks > 1)
    for (size_t ch = 0; ch < nchunks; ++ch) {
      double se = 0, sd = 0, sk = 0;
      const size_t end = std::min(n, (ch + 1) * kChunk);
      for (size_t i = ch * kChunk; i < end; ++i) {
        const double mx = 0.5 * (old_x[i] + s.vx[i]), my = 0.5 * (old_y[i] + s.vy[i]),
                     mz = 0.5 * (old_z[i] + s.vz[i]);
        se += dta * (s.fx[i] * mx + s.fy[i] * my + s.fz[i] * mz);
        // Reaction of constraints and prescribed motion: the change they made to the velocity.
        se += s.mass[i] * ((s.vx[i] - vpre_x_[i]) * mx + (s.vy[i] - vpre_y_[i]) * my +
                           (s.vz[i] - vpre_z_[i]) * mz);
        sd += dampc * dta * s.mass[i] * (mx * mx + my * my + mz * mz);
        // Kinetic energy at t(n) as m v(n-1/2).v(n+1/2) / 2: with the strain energy at t(n) this
        // is the quantity central differences conserve exactly for a linear system.
        sk += 0.5 * s.mass[i] * (old_x[i] * s.vx[i] + old_y[i] * s.vy[i] + old_z[i] * s.vz[i]);
      }
      pe[ch] = se;
      pd[ch] = sd;
      pk[ch] = sk;
    }
    for (size_t ch = 0; ch < nchunks; ++ch) {
      ext += pe[ch];
      damp += pd[ch];
      ke += pk[ch];
    }
  }
  s.energy.external_work += ext;
  s.energy.damping += damp;
  if (s.rotations) {
    for (size_t i = 0; i < n; ++i)
      ke +=
          0.5 * s.inertia[i] * (old_wx_[i] * s.wx[i] + old_wy_[i] * s.wy[i] + old_wz_[i] * s.wz[i]);
  }
  for (const auto& c : components_) ke += c->kinetic_energy(model_, s);
  s.energy.kinetic = ke;
  s.energy.internal = s.internal_pending;
  s.energy.hourglass = s.hourglass_pending;
  s.energy_time = s.time;
}

void Solver::sum_element_work() {
  State& s = state_;
  double di = 0, dh = 0;
  for (auto& b : s.hex_blocks) {
    const double bi = chunked_sum(b.size(), [&](size_t e) { return b.d_internal[e]; });
    // The same pass books each element's share (the field output; summed per part it is the
    // part's figure): chunks own disjoint elements, so any thread count gives the same bits.
    const double bh = chunked_sum(b.size(), [&](size_t e) {
      b.hourglass_energy[e] += b.d_hourglass[e];
      return b.d_hourglass[e];
    });
    s.part_internal[b.part] += bi;
    s.part_hourglass[b.part] += bh;
    di += bi;
    dh += bh;
  }
  s.internal_pending += di;
  s.hourglass_pending += dh;
}

void Solver::check_energy() {
  State& s = state_;
  if (s.energy.internal > 0)
    s.max_hourglass_ratio = std::max(s.max_hourglass_ratio, s.energy.hourglass / s.energy.internal);
  const double den = s.energy.initial_total + s.energy.external_work;
  const double scale = std::max({std::abs(den), s.energy.kinetic, s.energy.internal});
  // Against the run's peak, not the present scale: when gravity's work is external work, the
  // denominator and the kinetic energy both pass through zero at a pendulum's turning point, and
  // their ratio there says nothing about stability.
  energy_peak_ = std::max(energy_peak_, scale);
  if (s.cycle > 100 && scale > 1e-9 && std::abs(den) > 1e-3 * energy_peak_) {
    const double r = s.energy.ratio();
    if (r < model_.controls.energy_ratio_min || r > model_.controls.energy_ratio_max) {
      FailureInfo f;
      f.what = "energy_ratio";
      f.reason = fmt::format(
          "the energy ratio is {:.4f}, outside [{}, {}], at t = {:.6e} s (cycle {}): "
          "the run is unstable or a constraint does work it should not",
          r, model_.controls.energy_ratio_min, model_.controls.energy_ratio_max, s.time, s.cycle);
      fail(f);
    }
  }
}

void Solver::cycle() {
  State& s = state_;
  if (!forces_ready_) compute_forces();
  update_velocities();
  check_energy();
  const size_t n = s.nodes();
  const double dt = s.dt;
#pragma omp parallel for schedule(static) if (n > kParallelNodes)
  for (size_t i = 0; i < n; ++i) {
    s.x[i] += dt * s.vx[i];
    s.y[i] += dt * s.vy[i];
    s.z[i] += dt * s.vz[i];
  }
  lap(stage_nodal);
  for (size_t k = 0; k < components_.size(); ++k) {
    components_[k]->update_positions(model_, s, dt);
    lap(stage_components + k);
  }
  s.time += dt;
  s.dt_prev2 = s.dt_prev;
  s.dt_prev = dt;
  ++s.cycle;
  compute_forces();
  sum_element_work();
  lap(stage_nodal);
}

void Solver::refresh_summary() {
  state_.summary_items.clear();
  for (const auto& c : components_) c->summarize(model_, state_, state_.summary_items);
}

void Solver::fail(FailureInfo f) {
  refresh_summary();
  f.time = state_.time;
  f.cycle = state_.cycle;
  throw RunFailure(std::move(f));
}

void Solver::run(const RunOptions& opt, Observer& obs) {
#ifdef _OPENMP
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
#endif
  State& s = state_;
  const double end = opt.end_time > 0 ? opt.end_time : model_.controls.end_time;
  const auto t0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (!forces_ready_) compute_forces();
  for (auto& st : s.stage_seconds) st.second = 0.0;
  lap_last_ = std::chrono::steady_clock::now();
  obs.on_start(model_, s, channels_);

  const double dh = model_.output.history_interval, df = model_.output.field_interval,
               de = model_.output.energy_interval;
  std::vector<double> prev(channels_.size()), cur(channels_.size()), interp(channels_.size());
  auto sample = [&](std::vector<double>& out) {
    for (size_t c = 0; c < channels_.size(); ++c) out[c] = channels_[c].value(model_, s);
  };
  sample(cur);
  obs.on_history(model_, s, s.time, cur);
  obs.on_energy(model_, s);
  refresh_summary();
  obs.on_field(model_, s);
  int64_t nh = 1, nf = 1, ne = 1;
  double t_prev = s.time;
  double last_progress = 0;
  const double eps = 1e-9 * dh;
  bool interrupted = false;
  lap(stage_outputs);
  while (s.time < end - 1e-12 * end) {
    if (opt.stop_request && *opt.stop_request) {
      interrupted = true;
      break;
    }
    prev.swap(cur);
    t_prev = s.time;
    // Land the last step on the end time.
    if (s.time + s.dt > end) s.dt = end - s.time;
    cycle();
    sample(cur);
    // History channels at exact multiples of the interval, interpolated between cycles.
    while (nh * dh <= s.time + eps) {
      const double th = nh * dh;
      const double w =
          s.time > t_prev ? std::clamp((th - t_prev) / (s.time - t_prev), 0.0, 1.0) : 1.0;
      for (size_t c = 0; c < cur.size(); ++c) interp[c] = prev[c] + w * (cur[c] - prev[c]);
      obs.on_history(model_, s, th, interp);
      ++nh;
    }
    if (ne * de <= s.time + eps) {
      obs.on_energy(model_, s);
      while (ne * de <= s.time + eps) ++ne;
    }
    if (nf * df <= s.time + eps * df / dh) {
      refresh_summary();
      obs.on_field(model_, s);
      while (nf * df <= s.time + eps * df / dh) ++nf;
    }
    const double w = wall();
    if (w - last_progress > 0.25) {
      obs.on_progress(model_, s, w);
      last_progress = w;
    }
    lap(stage_outputs);
  }
  refresh_summary();
  lap(stage_outputs);
  if (interrupted)
    obs.on_interrupted(model_, s, wall());
  else
    obs.on_end(model_, s, wall());
}

}  // namespace legsim
