#include <fmt/format.h>

#include <cmath>

#include "discrete/discrete_defs.hpp"
#include "discrete/muscle.hpp"

namespace legsim {

const char* to_string(DiscreteKind k) {
  switch (k) {
    case DiscreteKind::spring:
      return "spring";
    case DiscreteKind::ligament:
      return "ligament";
    case DiscreteKind::muscle:
      return "muscle";
    case DiscreteKind::external_force:
      return "external_force";
    case DiscreteKind::bushing:
      return "bushing";
  }
  return "?";
}

namespace {

void check_curve(const DiscreteElementDef& e, int c, const std::vector<Curve>& curves,
                 const char* what) {
  if (c >= static_cast<int>(curves.size()))
    throw InputError(e.where, fmt::format("{} element {}: the {} curve is not defined",
                                          to_string(e.kind), e.id, what));
}

void check_law(const DiscreteElementDef& e, const ForceLaw& l, const std::vector<Curve>& curves,
               const char* axis) {
  check_curve(e, l.curve, curves, "loading");
  check_curve(e, l.unload_curve, curves, "unloading");
  auto bad = [&](const std::string& what) {
    throw InputError(e.where,
                     fmt::format("{} element {}{}: {}", to_string(e.kind), e.id, axis, what));
  };
  if (l.curve < 0 && l.stiffness < 0) bad("the stiffness must be >= 0");
  if (l.unload_curve < 0 && l.unload_stiffness < 0) bad("the unloading stiffness must be >= 0");
  if (l.hysteresis_slope < 0) bad("the hysteresis slope must be >= 0");
  if (l.hysteresis() && l.hysteresis_slope > 0) {
    // Between the functions the force moves with the hysteresis slope. Where the unloading
    // function is steeper than that slope, the force goes out along it and comes back above it,
    // so every load cycle creates energy (measured: 125 J from the tibia-fibula bushing in a
    // 4 m/s pendulum test, with 4.637 N/mm against 155.3 N/mm unloading).
    const double ku = l.unload_curve >= 0 ? curves[l.unload_curve].max_slope() : l.unload_stiffness;
    if (l.hysteresis_slope < ku)
      bad(
          fmt::format("the hysteresis slope ({:.6g} N/m) is below the steepest slope of the "
                      "unloading function ({:.6g} N/m): the model would create energy on every "
                      "load cycle; give a slope >= {:.6g} N/m, or 0 for an instant transition",
                      l.hysteresis_slope, ku, ku));
  }
  if (l.curve < 0 && l.unload_curve < 0 && l.unload_stiffness > l.stiffness)
    bad("the unloading stiffness must not exceed the loading stiffness (the hysteresis model "
        "unloads "
        "below the loading function)");
}

}  // namespace

void validate_discrete(DiscreteModel& d, const std::vector<Curve>& curves, size_t nodes) {
  for (const auto& pm : d.masses) {
    if (pm.node < 0 || pm.node >= static_cast<int32_t>(nodes))
      throw InputError(pm.where, "point mass: the node is not defined");
    if (!(pm.mass > 0))
      throw InputError(pm.where, fmt::format("point mass: the mass must be > 0 (got {})", pm.mass));
  }
  for (auto& e : d.elements) {
    const char* kind = to_string(e.kind);
    auto bad = [&](const std::string& what) {
      throw InputError(e.where, fmt::format("{} element {}: {}", kind, e.id, what));
    };
    for (const DiscreteEnd* end : {&e.a, &e.b}) {
      if (end->is_patch()) {
        if (end->node >= 0 || end->body != 0) bad("an end is a node, a rigid body or a patch");
        if (end->weights.size() != end->patch.size())
          bad(fmt::format("a patch end has {} nodes but {} weights", end->patch.size(),
                          end->weights.size()));
        double sum = 0;
        for (size_t i = 0; i < end->patch.size(); ++i) {
          if (end->patch[i] < 0 || end->patch[i] >= static_cast<int32_t>(nodes))
            bad("a node of a patch end is not defined");
          if (!(end->weights[i] > 0))
            bad(fmt::format("the weights of a patch end must be > 0 (got {})", end->weights[i]));
          sum += end->weights[i];
        }
        if (std::abs(sum - 1.0) > 1e-9)
          bad(fmt::format("the weights of a patch end must sum to 1 (got {})", sum));
        continue;
      }
      if (end->node >= static_cast<int32_t>(nodes)) bad("a node is not defined");
      if (end->node < 0 && end->body == 0) bad("each end needs a node, a rigid body or a patch");
    }
    if (e.a.node >= 0 && e.a.node == e.b.node) bad("both ends are the same node");
    if (e.a.is_patch() && e.a.patch == e.b.patch) bad("both ends are the same patch");
    if (e.damping < 0) bad(fmt::format("the damping must be >= 0 (got {})", e.damping));
    check_curve(e, e.damping_curve, curves, "damping");
    switch (e.kind) {
      case DiscreteKind::spring:
      case DiscreteKind::ligament:
        check_law(e, e.law, curves, "");
        if (e.failure_force < 0 || e.failure_strain < 0)
          bad("failure force and strain must be >= 0");
        if (e.pretension == Pretension::strain && !(e.pretension_value > -1))
          bad("the pretension strain must be > -1");
        if (e.pretension == Pretension::force && e.pretension_value < 0)
          bad("the pretension force must be >= 0");
        break;
      case DiscreteKind::muscle: {
        const MuscleDef& m = e.muscle;
        if (m.max_force < 0) bad("the maximum isometric force must be >= 0");
        if (m.max_force > 0 && m.activation_curve < 0 && m.tendon_stiffness <= 0 &&
            m.passive == PassiveMuscle::none)
          bad("a muscle without activation curve and passive element transmits no force");
        if (m.passive == PassiveMuscle::curve && m.passive_curve < 0)
          bad("the passive element needs a curve");
        check_curve(e, m.passive_curve, curves, "passive");
        check_curve(e, m.activation_curve, curves, "activation");
        if (m.optimal_length < 0 || m.max_velocity < 0 || m.rest_length < 0 ||
            m.tendon_stiffness < 0 || m.tendon_slack < 0 || m.damping < 0 || m.tau_activation < 0 ||
            m.tau_deactivation < 0)
          bad("lengths, speeds, stiffnesses and time constants must be >= 0");
        if (m.fv_lengthening != 0 && m.fv_lengthening <= 1)
          bad("the eccentric force limit must be > 1");
        break;
      }
      case DiscreteKind::external_force:
        if (e.force_curve < 0) bad("an external force element needs a force curve");
        check_curve(e, e.force_curve, curves, "force");
        break;
      case DiscreteKind::bushing:
        for (int k = 0; k < 3; ++k) {
          check_law(e, e.axes[k], curves, k == 0 ? " (x)" : (k == 1 ? " (y)" : " (z)"));
          if (e.axis_damping[k] < 0) bad("the damping must be >= 0");
        }
        if (std::abs(det(e.frame) - 1.0) > 1e-6)
          bad("the bushing frame must be a rotation (orthonormal, right-handed)");
        break;
    }
  }
}

}  // namespace legsim
