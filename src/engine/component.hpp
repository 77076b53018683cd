#pragma once
// Mechanics beyond the solid blocks (shells, rigid bodies and joints, discrete elements, contact)
// plug into the explicit cycle as components. The cycle calls every component at fixed stages, in
// the fixed order of make_components(), so results do not depend on threads or registration.
//
// Force conventions (State arrays, all zeroed by the solver before the force stage):
//   ix/iy/iz  internal forces of other element kinds (shells): the force the element needs, like
//             the solids' f_int; the component books its own internal/hourglass energy.
//   cx/cy/cz  forces applied to nodes by contact and discrete elements (springs, ligaments,
//             muscles): the load-path forces written as the .vtu "external_force"; the component
//             books their energy (contact, discrete internal, damping).
//   mx/my/mz  nodal moments (rotational degrees of freedom, when enabled), total from all sources.
// The nodal acceleration is (f_ext + c - f_int_solids - i) / m.
#include <memory>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"
#include "engine/step_limit.hpp"

namespace legsim {

struct Channel;

class Component {
 public:
  virtual ~Component() = default;
  virtual std::string name() const = 0;
  // Once, after the solid blocks and their masses exist: add nodal masses/inertias, allocate state.
  virtual void initialize(const Model&, State&) {}
  // Force stage at t(n): add to the arrays above. Called after the solid element forces.
  virtual void forces(const Model&, State&) {}
  // The largest stable step this component allows (before the scale factor).
  virtual StepLimit stable_timestep(const Model&, const State&) const { return {}; }
  // After the free velocity update and the rigid walls, before prescribed motion and SPCs:
  // kinematic constraints (rigid bodies set the velocities of their nodes). dta is the step
  // the velocities were advanced over.
  virtual void constrain_velocities(const Model&, State&, double /*dta*/) {}
  // After the position update (rigid bodies place their nodes exactly).
  virtual void update_positions(const Model&, State&, double /*dt*/) {}
  // Energy the component holds outside the nodal kinetic energy (bodies without nodes).
  virtual double kinetic_energy(const Model&, const State&) const { return 0.0; }
  // Output channels (joint reactions, sensors, contact forces, ...).
  virtual void add_channels(const Model&, std::vector<Channel>&) {}
  // Summary items (largest joint violation, contact counts, added mass per part, ...).
  virtual void summarize(const Model&, const State&,
                         std::vector<std::pair<std::string, double>>&) const {}
};

// The components a model needs, in cycle order. Each layer adds one line in components.cpp.
std::vector<std::unique_ptr<Component>> make_components(const Model& model);

}  // namespace legsim
