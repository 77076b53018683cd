#pragma once
// The generated leg as a plain mesh: what the keyword/.vtu writers and the report need.
// Coordinates in metres, SAE axes (x anterior, y right, z distal along the tibia), origin at the
// heel origin: on the plantar skin plane, below the posterior-most point of the calcaneus, in the
// calcaneus mid-plane.
#include <array>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace legsim::anatomy {

enum class Side { right, left };
enum class PartKind { shell, solid };

struct Part {
  std::string name;
  std::string bone;
  PartKind kind = PartKind::shell;
  double thickness = 0;  // m, shells only
  double density = 0;    // kg/m^3 (0 for rigid bodies: their mass is a target, see RigidBody)
  double target_mass = 0;
  bool rigid = false;
};

struct Region {
  std::string bone, name;
};

struct NodeSet {
  std::string name;
  std::vector<int> nodes;  // 1-based ids
};

// A ligament's or muscle's attachment as weights over its bone's surface nodes: their weighted
// mean lies on the surface at the attachment point (tangentially exact), at any mesh level. The
// node set of the same name lists the nodes around the point without weights.
struct AttachmentWeights {
  std::string name;
  std::vector<int> nodes;       // 1-based ids
  std::vector<double> weights;  // > 0, summing to one
};

struct SegmentSet {
  std::string name;
  std::vector<std::array<int, 4>> faces;  // 1-based ids, outward
};

// One of the three forefoot bodies: its closed facet surface is the shells of `part`.
struct RigidBody {
  std::string name;
  int part = -1;
  double mass = 0;
  Vec3 cg_target;
  std::array<double, 3> inertia{};
};

struct LegMesh {
  std::vector<double> x, y, z;  // node i has id i + 1
  // Shells: 4 ids, a triangle repeats the 3rd. Hexes: 8 ids, LS-DYNA order.
  std::vector<std::array<int, 4>> shells;
  std::vector<int> shell_part, shell_region;  // part index (0-based), region index + 1 (0 none)
  std::vector<std::array<int, 8>> hexes;
  std::vector<int> hex_part, hex_region;
  std::vector<Part> parts;
  std::vector<Region> regions;
  std::vector<NodeSet> node_sets;
  std::vector<SegmentSet> segment_sets;
  std::vector<RigidBody> rigid_bodies;
  std::vector<AttachmentWeights> attachment_weights;

  int add_node(const Vec3& p) {
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
    return static_cast<int>(x.size());
  }
  Vec3 node(int id) const { return {x[id - 1], y[id - 1], z[id - 1]}; }
  std::size_t num_nodes() const { return x.size(); }
  int find_part(const std::string& name) const;
  const NodeSet* find_node_set(const std::string& name) const;
  const AttachmentWeights* find_attachment_weights(const std::string& name) const;
  const SegmentSet* find_segment_set(const std::string& name) const;
};

struct AnatomyParams;

// Generates the leg. level 0 is about the thesis's resolution; each level halves the element
// size (4x the shells, 8x the solids). Left is the exact mirror of right (y -> -y).
LegMesh generate_leg(const AnatomyParams& params, Side side, int level);

// Outer surface of one bone (the shells of the named bone's cortical or rigid parts).
std::vector<std::array<int, 4>> bone_surface(const LegMesh& mesh, const std::string& bone);

}  // namespace legsim::anatomy
