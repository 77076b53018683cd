#pragma once
// Discrete elements between two nodes (springs, dampers, ligaments, Hill muscles, external forces
// along a line, 3-DOF bushings) and point masses: the fixed definitions, in SI. Model::discrete
// holds them; the discrete component (engine/discrete_component.hpp) gives them mechanics.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/vec3.hpp"

namespace legsim {

// A force-deflection law with the MADYMO hysteresis model: the force loads along the loading
// function, unloads along the unloading function and moves between the two with the hysteresis
// slope. Without an unloading function the law is elastic on the loading function.
struct ForceLaw {
  double stiffness = 0;         // linear loading stiffness, N/m (used when curve < 0)
  int curve = -1;               // loading function: force (N) vs deflection (m, or strain)
  double unload_stiffness = 0;  // linear unloading stiffness, N/m (used when unload_curve < 0)
  int unload_curve = -1;        // unloading function
  double hysteresis_slope = 0;  // N/m; 0: infinitely steep (jump between the functions)
  bool hysteresis() const { return unload_curve >= 0 || unload_stiffness > 0; }
};

enum class DiscreteKind { spring, ligament, muscle, external_force, bushing };
const char* to_string(DiscreteKind k);

// One end of an element: a node, a rigid body (reached through its reference node, which the
// rigid-body component publishes in State::bodies), or a patch of nodes. A patch end is the
// weighted mean of its nodes' positions, and the force on it goes to the nodes by the same weights
// (an interpolation constraint in translation, like LS-DYNA's *CONSTRAINED_INTERPOLATION or
// Nastran's RBE3), so it does work only through the mean's motion. It attaches an element to an
// area of a surface whatever the mesh: the end point and the element's length do not depend on
// how many nodes the area holds or how they are numbered.
struct DiscreteEnd {
  int32_t node = -1;
  int64_t body = 0;             // rigid body id when node < 0 and patch is empty
  std::vector<int32_t> patch;   // patch end: node indices
  std::vector<double> weights;  // patch end: positive, summing to one
  bool is_patch() const { return !patch.empty(); }
};

enum class PassiveMuscle { none, curve, soleus, gastrocnemius };

struct MuscleDef {
  double max_force = 0;       // maximum isometric force F_max, N
  double optimal_length = 0;  // contractile-element length of maximum force, m (0: initial)
  double max_velocity = 0;    // maximum shortening speed, m/s (0: 10 optimal lengths per second)
  double fl_width = 0;        // force-length width (0: the Thelen 2003 value)
  double fv_shape = 0;        // Hill's a/F0 (0: the Hill 1938 value)
  double fv_lengthening = 0;  // eccentric force limit / F_max (0: default)
  double tau_activation = 0, tau_deactivation = 0;  // s (0: defaults)
  int activation_curve = -1;  // neural excitation u(t) in [0, 1]; -1: none (cadaver, a = 0)
  PassiveMuscle passive = PassiveMuscle::none;
  int passive_curve = -1;       // passive force (N) vs elongation (m) beyond rest_length
  double passive_scale = 1;     // share of a thesis polynomial (gastrocnemius heads 6 : 10)
  double rest_length = 0;       // passive slack length, m (0: initial contractile length)
  double tendon_stiffness = 0;  // series tendon, N/m; 0: no tendon (rigid)
  double tendon_slack = 0;  // tendon slack length, m (0: the tendon starts slack-free at L0 - Lce0)
  double initial_ce_length = 0;  // with a tendon: initial contractile length, m (0: optimal length)
  double damping = 0;            // parallel damper, N s/m
};

enum class Pretension { none, force, strain };

struct DiscreteElementDef {
  int64_t id = 0;
  std::string name;  // channel prefix; empty: "discrete<id>"
  DiscreteKind kind = DiscreteKind::spring;
  DiscreteEnd a, b;
  // Springs and ligaments: deflection = length - free (slack) length; tension positive.
  ForceLaw law;
  double damping = 0;            // N s/m (used when damping_curve < 0)
  int damping_curve = -1;        // damping force (N) vs elongation rate (m/s)
  double free_length = -1;       // spring free length, m; < 0: the initial length
  bool strain_abscissa = false;  // ligament curves in engineering strain of the slack length
  Pretension pretension = Pretension::none;
  double pretension_value = 0;  // N (force) or - (strain: slack = initial length / (1 + value))
  double failure_force = 0, failure_strain = 0;  // 0: none
  MuscleDef muscle;
  // External force along the element: tension = scale * curve(t), pulling the ends together.
  int force_curve = -1;
  double scale = 1.0;
  // Bushings: relative displacement of b from a in a fixed frame (rows: local axes).
  std::array<ForceLaw, 3> axes{};
  std::array<double, 3> axis_damping{};  // N s/m
  Mat3 frame = Mat3::identity();
  SourceLocation where;
  std::string channel_name() const { return name.empty() ? "discrete" + std::to_string(id) : name; }
};

struct PointMass {
  int32_t node = -1;
  double mass = 0;  // kg
  SourceLocation where;
};

struct DiscreteModel {
  std::vector<DiscreteElementDef> elements;
  std::vector<PointMass> masses;
  bool empty() const { return elements.empty() && masses.empty(); }
};

// Checks ranges and curve references (InputError with the definition's location); called from
// Model::finalize().
void validate_discrete(DiscreteModel& d, const std::vector<Curve>& curves, size_t nodes);

}  // namespace legsim
