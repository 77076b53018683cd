#pragma once
// The model: everything fixed for a run (geometry, topology, materials, boundary conditions,
// controls, output requests), in SI units. Its changing counterpart is State (state.hpp).
// Readers (YAML scenarios, LS-DYNA keyword decks) fill a Model; finalize() checks it and builds
// the derived tables the solver needs.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "contact/contact_def.hpp"
#include "core/curve.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "core/vec3.hpp"
#include "discrete/discrete_defs.hpp"
#include "fe/hourglass.hpp"
#include "fe/material.hpp"
#include "rigid/rigid_defs.hpp"
#include "sensors/sensor_defs.hpp"

namespace legsim {

// Nodes as structure of arrays; index i is the solver's node, id[i] the user's node id.
struct Nodes {
  std::vector<int64_t> id;
  std::vector<double> x, y, z;  // initial coordinates, m
  size_t size() const { return id.size(); }
  void add(int64_t nid, double px, double py, double pz) {
    id.push_back(nid);
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
};

enum class SectionKind { solid, shell };

struct Section {
  int64_t id = 0;
  SectionKind kind = SectionKind::solid;
  int element_formulation = 1;  // LS-DYNA ELFORM (solid 1: one-point hex; shell 2: Belytschko-Tsay)
  double thickness = 0;         // shells, m
  std::array<double, 4> node_thickness{};  // shells: T1..T4 at the element's nodes, m
  int through_thickness_points = 5;
  SourceLocation where;
};

struct Part {
  int64_t id = 0;
  std::string name;
  int64_t section_id = 0, material_id = 0;
  std::optional<HourglassControl> hourglass;  // unset: the model default
  int section = -1, material = -1;            // resolved indices
  SourceLocation where;
};

// 8-node hexahedra (degenerate wedges/tetrahedra as repeated nodes), as read. finalize() groups
// them into homogeneous blocks per part.
struct HexElements {
  std::vector<int64_t> id;
  std::vector<int64_t> part_id;
  std::vector<std::array<int32_t, 8>> nodes;  // node indices (not ids)
  std::vector<SourceLocation> where;
  size_t size() const { return id.size(); }
};

// 4-node shells (triangles repeat the third node), as read; the shell layer gives them mechanics.
struct ShellElements {
  std::vector<int64_t> id;
  std::vector<int64_t> part_id;
  std::vector<std::array<int32_t, 4>> nodes;
  std::vector<std::array<double, 4>> thickness;  // per node, m; 0 = from the section
  std::vector<SourceLocation> where;
  size_t size() const { return id.size(); }
};

struct NodeSet {
  int64_t id = 0;
  std::string name;
  std::vector<int32_t> nodes;  // node indices
};

struct PartSet {
  int64_t id = 0;
  std::string name;
  std::vector<int64_t> parts;  // part ids
};

// A list of element ids (solids or shells). A title "region:<bone>:<region>" labels an anatomical
// region for the injury analysis.
struct ElementSet {
  int64_t id = 0;
  std::string name;
  bool shells = false;
  std::vector<int64_t> elements;
};

// Faces given by 3 or 4 node indices (articular surfaces, contact surfaces).
struct SegmentSet {
  int64_t id = 0;
  std::string name;
  std::vector<std::array<int32_t, 4>> segments;
};

enum Dof : uint8_t { dof_x = 1, dof_y = 2, dof_z = 4, dof_rx = 8, dof_ry = 16, dof_rz = 32 };

struct NodalConstraint {  // *BOUNDARY_SPC
  std::vector<int32_t> nodes;
  uint8_t dofs = 0;  // Dof bit mask
};

enum class MotionKind { displacement, velocity, acceleration };

struct PrescribedMotion {  // *BOUNDARY_PRESCRIBED_MOTION
  std::vector<int32_t> nodes;
  int component = 0;  // 0 x, 1 y, 2 z
  MotionKind kind = MotionKind::velocity;
  int curve = -1;  // index into Model::curves
  double scale = 1.0;
  double birth = 0.0, death = 1e30;
};

struct NodalLoad {  // *LOAD_NODE: force = scale * curve(t) along direction
  std::vector<int32_t> nodes;
  Vec3 direction{0, 0, 1};
  int curve = -1;
  double scale = 1.0;
};

struct InitialVelocity {
  std::vector<int32_t> nodes;  // empty + all = true: every node
  bool all = false;
  Vec3 velocity;
  Vec3 angular_velocity;  // rad/s about centre (INITIAL_VELOCITY_GENERATION)
  Vec3 centre;
};

// A stationary planar rigid wall (*RIGIDWALL_PLANAR): nodes may not pass to the back of the plane.
// *MAT_RIGID card 2: how the rigid body made of this material's parts is constrained.
// CMO +1: CON1/CON2 are global translational/rotational constraint codes; -1: local (CON1 is a
// coordinate system id); 0: none.
struct RigidMaterialConstraint {
  int64_t material_id = 0;
  int cmo = 0;
  int64_t con1 = 0, con2 = 0;
  SourceLocation where;
};

struct RigidWall {
  int64_t id = 0;
  Vec3 point;
  Vec3 normal{0, 0, 1};  // unit, pointing to the side where nodes live
  double friction = 0.0;
  std::vector<int32_t> nodes;  // slave nodes; empty = every node
};

struct Controls {
  double end_time = 0;
  double timestep_scale = 0.9;  // TSSFAC
  double initial_timestep = 0;  // 0: from the elements
  double max_timestep = 0;      // 0: no limit
  double mass_scaling_dt = 0;   // DT2MS target (shell/mass-scaling layer)
  // Hold band of the step below the mass-scaling target: the step stays constant while the
  // elements' estimate lies within [1, 1 + band] of it, and is reset to (1 - band/2) of the
  // estimate when the estimate leaves that band (at once when it falls). 0: the step follows
  // the estimate every cycle (solver.cpp, stable_timestep, says why it should not).
  double timestep_hold = 0.01;
  double max_added_mass_ratio = 0;  // stop when added mass / physical mass exceeds this; 0: never
  double bulk_viscosity_q1 = 1.5, bulk_viscosity_q2 = 0.06;
  HourglassControl hourglass;
  double mass_damping = 0;      // global mass-proportional damping coefficient, 1/s
  int mass_damping_curve = -1;  // index into curves: a factor on mass_damping over time (-1: 1)
  Vec3 gravity;                 // body acceleration, m/s^2
  // Numerical failure detection.
  double energy_ratio_min = 0.5, energy_ratio_max = 1.5;
  double min_timestep_ratio = 1e-3;  // stop if dt < ratio * initial dt
};

// A channel made of other channels: sum of coefficient x channel (a load cell read from several
// springs, a sign convention changed, a component renamed). Terms refer to channels by name.
struct DerivedChannel {
  std::string name, unit, convention;
  std::vector<std::pair<std::string, double>> terms;
  int cfc = 0;
};

struct OutputRequests {
  double history_interval = 0;  // 0: end_time / 1000
  double field_interval = 0;    // 0: end_time / 20
  double energy_interval = 0;   // 0: history_interval
  std::vector<int32_t> history_nodes;
  std::vector<DerivedChannel> derived;
};

struct Model;
// Names of the anatomical regions ("region:<bone>:<name>" element sets, shells and solids alike),
// unique, in order of first appearance; an element's region id is its index + 1 (0: none).
std::vector<std::string> region_names(const Model& m);
int region_id(const std::vector<std::string>& names, const std::string& set_name);

// What a model built on the generated anatomy was built from (legmodel/leg_model.cpp): the
// occupant size sets the injury criteria's critical values (summary.json "model").
struct ModelAnatomy {
  std::string size;  // anthropometry preset: female05, male50 or male95; empty: not a leg model
  std::string side;  // right or left
  int level = 0;     // mesh refinement level
};

struct Model {
  std::string title;
  std::string source;      // input file
  UnitSystem input_units;  // the units the input was written in (already converted)
  Nodes nodes;
  HexElements hexes;
  ShellElements shells;
  std::vector<Part> parts;
  std::vector<Section> sections;
  std::vector<Material> materials;
  std::vector<Curve> curves;
  std::vector<NodeSet> node_sets;
  std::vector<PartSet> part_sets;
  std::vector<ElementSet> element_sets;
  std::vector<SegmentSet> segment_sets;
  std::vector<NodalConstraint> constraints;
  std::vector<PrescribedMotion> prescribed;
  std::vector<NodalLoad> loads;
  std::vector<InitialVelocity> initial_velocities;
  std::vector<RigidWall> rigid_walls;
  std::vector<RigidMaterialConstraint> rigid_constraints;
  std::vector<ContactDef> contacts;  // contact interfaces (contact/contact_def.hpp)
  DiscreteModel discrete;  // springs, ligaments, muscles, bushings, point masses (discrete layer)
  RigidModel rigid;        // rigid bodies and joints (rigid/rigid_defs.hpp)
  SensorModel sensors;  // section forces, accelerometers, orientations, CFC filters (sensors layer)
  Controls controls;
  OutputRequests output;
  std::vector<std::string> warnings;  // e.g. unsupported keywords, listed once at start
  ModelAnatomy anatomy;               // set by the leg model builder

  // Lookups by user id; -1 if absent.
  int node_index(int64_t id) const;
  int part_index(int64_t id) const;
  int material_index(int64_t id) const;
  int section_index(int64_t id) const;
  int curve_index(int64_t id) const;
  int node_set_index(int64_t id) const;
  int part_set_index(int64_t id) const;
  // Rebuilds the id -> index maps after nodes were added.
  void index_nodes();

  // Resolves references (parts -> material/section), validates ranges, and throws InputError
  // with the definition's location for anything inconsistent.
  void finalize();

 private:
  std::unordered_map<int64_t, int32_t> node_map_;
};

}  // namespace legsim
