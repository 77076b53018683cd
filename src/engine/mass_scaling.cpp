#include "engine/mass_scaling.hpp"

#include <fmt/format.h>
#include <cmath>

#include "engine/solver.hpp"

namespace legsim {

void check_added_mass(const Model& m, const State& s) {
  const double limit = m.controls.max_added_mass_ratio;
  if (!(limit > 0) || !(s.added_mass > 0)) return;
  double m0 = 0;
  for (double v : s.mass0) m0 += v;
  if (s.added_mass > limit * m0) {
    FailureInfo f;
    f.what = "added_mass";
    f.time = s.time;
    f.cycle = s.cycle;
    f.reason = fmt::format(
        "mass scaling added {:.4e} kg, more than {:.4g} % of the physical mass {:.4e} kg, "
        "at t = {:.6e} s (cycle {})",
        s.added_mass, 100 * limit, m0, s.time, s.cycle);
    throw RunFailure(f);
  }
}

namespace {

class MassScalingComponent : public Component {
 public:
  std::string name() const override { return "mass_scaling"; }

  void initialize(const Model& m, State& s) override {
    if (s.part_added_mass.size() != m.parts.size()) s.part_added_mass.assign(m.parts.size(), 0.0);
    factor_.resize(s.hex_blocks.size());
    for (size_t bi = 0; bi < s.hex_blocks.size(); ++bi)
      factor_[bi].assign(s.hex_blocks[bi].size(), 1.0);
    // The solids' steps before the first cycle (velocities are still zero, so this changes no
    // stress): mass added now is in place before the initial kinetic energy is taken.
    std::vector<double> scratch(s.hex_force.size());
    HexKernelArgs a = hex_kernel_args(m, s);
    a.dt_prev = a.dt_prev2 = 0.0;
    for (auto& b : s.hex_blocks)
      hex_forces(b, hex_material(m, m.materials[b.material]), a, 0, b.size(), scratch.data());
    scale(m, s);
  }

  void forces(const Model& m, State& s) override {
    scale(m, s);
    check_added_mass(m, s);
  }

 private:
  void scale(const Model& m, State& s) {
    const double target = mass_scaling_target(m);
    if (!(target > 0)) return;
    for (size_t bi = 0; bi < s.hex_blocks.size(); ++bi) {
      HexBlock& b = s.hex_blocks[bi];
      const double rho = m.materials[b.material].density;
      for (size_t e = 0; e < b.size(); ++e) {
        if (!b.alive[e]) continue;
        double& f = factor_[bi][e];
        const double added = scale_element_mass(b.dt_stable[e], rho * b.volume0[e], target, f);
        if (added > 0) {
          for (int k = 0; k < 8; ++k) s.mass[b.conn[8 * e + k]] += added / 8.0;
          s.added_mass += added;
          s.part_added_mass[b.part] += added;
        }
        b.dt_stable[e] *= std::sqrt(f);
      }
    }
  }

  std::vector<std::vector<double>> factor_;  // per block and element: mass ratio
};

}  // namespace

std::unique_ptr<Component> make_mass_scaling_component(const Model& model) {
  if (!(model.controls.mass_scaling_dt > 0) && !(model.controls.max_added_mass_ratio > 0))
    return nullptr;
  return std::make_unique<MassScalingComponent>();
}

}  // namespace legsim
