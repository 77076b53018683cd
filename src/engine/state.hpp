#pragma once
// Everything that changes during a run (the counterpart of Model), allocated once before the time
// loop. Node arrays are structure of arrays; element state lives in the blocks.
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "engine/step_limit.hpp"
#include "fe/hex8.hpp"
#include "fe/shell.hpp"

namespace legsim {

struct Energy {
  double kinetic = 0, internal = 0, hourglass = 0, damping = 0, contact = 0, rigidwall = 0;
  double external_work = 0;
  double initial_total = 0;
  double total() const { return kinetic + internal + hourglass + damping + contact + rigidwall; }
  // Energy ratio in the LS-DYNA GLSTAT sense: total / (initial + external work).
  double ratio() const {
    const double den = initial_total + external_work;
    return den != 0 ? total() / den : 1.0;
  }
};

// Node-to-element-slot incidence (compressed rows): node i receives the forces in
// slots[start[i] .. start[i+1]), each slot an index of a 3-vector in an element-force array.
struct Incidence {
  std::vector<int64_t> start;
  std::vector<int64_t> slots;
};

// Kinematics of one rigid body, published by the rigid-body component for sensors and outputs.
struct RigidBodyState {
  std::string name;
  int64_t id = 0;
  Vec3 position;                     // centre of gravity, m
  Mat3 rotation = Mat3::identity();  // body-to-global
  Vec3 velocity;                     // of the centre of gravity, m/s (at t(n))
  Vec3 angular_velocity;             // global axes, rad/s
  Vec3 acceleration;                 // of the centre of gravity, m/s^2
  Vec3 angular_acceleration;         // global axes, rad/s^2
  int32_t node = -1;                 // the body's reference node (at the CG), -1 if none
};

struct State {
  double time = 0;
  double dt = 0;        // t(n+1) - t(n), the step being taken
  double dt_prev = 0;   // t(n) - t(n-1)
  double dt_prev2 = 0;  // t(n-1) - t(n-2)
  int64_t cycle = 0;

  std::vector<double> x, y, z;     // positions at t(n)
  std::vector<double> vx, vy, vz;  // velocities at t(n-1/2) before the update, t(n+1/2) after
  std::vector<double> ax, ay, az;  // accelerations at t(n)
  std::vector<double> fx, fy, fz;  // external nodal force at t(n) (loads, gravity)
  std::vector<double> ix, iy,
      iz;  // internal forces of component elements (shells), see component.hpp
  std::vector<double> cx, cy, cz;  // contact and discrete-element forces on the nodes (load paths)
  // Rotational degrees of freedom, allocated by enable_rotations() (shells, nodes on rigid bodies).
  bool rotations = false;
  std::vector<double> wx, wy, wz;  // angular velocities at t(n-1/2) / t(n+1/2), rad/s
  std::vector<double> mx, my, mz;  // nodal moments at t(n), N m
  std::vector<double> inertia;     // lumped rotary inertia, kg m^2 (isotropic per node)
  void enable_rotations() {
    if (rotations) return;
    rotations = true;
    for (auto* v : {&wx, &wy, &wz, &mx, &my, &mz, &inertia}) v->assign(x.size(), 0.0);
  }
  std::vector<double> mass;    // lumped mass including added mass, kg
  std::vector<double> mass0;   // physical lumped mass, kg
  std::vector<uint8_t> fixed;  // Dof bit mask of SPC constraints per node

  std::vector<HexBlock> hex_blocks;
  std::vector<double> hex_force;  // 24 per hexahedron: f_int in element slots
  Incidence hex_incidence;
  std::vector<ShellBlock> shell_blocks;  // filled by the shell component (shell_component.cpp)
  LaneVector shell_force;  // 24 per shell: f_int and moments of its 4 nodes (slots; 64-byte lines)

  std::vector<RigidBodyState> bodies;  // filled by the rigid-body component
  std::vector<Vec3> wall_force;        // per rigid wall, force exerted by the nodes on the wall, N

  // Energies refer to energy_time, the start of the current step t(n): the kinetic energy needs
  // v(n+1/2). The element work of the step just computed waits in the *_pending sums.
  Energy energy;
  double energy_time = 0;
  double internal_pending = 0, hourglass_pending = 0;
  double max_hourglass_ratio = 0;
  double dt_initial = 0, dt_min = 1e30;
  double dt_held = 0;  // the held step (Controls::timestep_hold)
  // What sets the current step and what set the smallest one: an element of a part, or a node,
  // joint, body or interface of a component; ids are user ids, -1 for none.
  StepLimit dt_control{1e30, "element", -1, -1};
  StepLimit dt_min_control{1e30, "element", -1, -1};
  double added_mass = 0;
  std::vector<double> part_added_mass;  // by Model::parts index, kg (mass_scaling.hpp)
  // Element work per part (solids and shells; LS-DYNA MATSUM), by Model::parts index, J: tells
  // which part carries the hourglass energy or goes unstable.
  std::vector<double> part_internal, part_hourglass;
  double component_kinetic = 0;
  // Items the components report (largest joint violation, contact counts, failures, ...), kept
  // current by the solver before each field output and at the end; written to summary.json.
  std::vector<std::pair<std::string, double>>
      summary_items;  // kinetic energy held by components (bodies without nodes)

  // Wall time of the run by stage (solid elements, each component, nodal update, outputs), in
  // the solver's fixed order; the stages add up to the time spent in the run loop. Like LS-DYNA's
  // timing summary: it tells which part of the model the cycles go to.
  std::vector<std::pair<std::string, double>> stage_seconds;

  size_t nodes() const { return x.size(); }
};

}  // namespace legsim
