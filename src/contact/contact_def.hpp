#pragma once
// Contact interface definitions: what the readers fill (SI units) and Model::contacts holds.
// The mechanics (surfaces, search, laws, friction) are in this folder; the engine's contact
// component (engine/contact_component.cpp) runs them in the cycle.
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace legsim {

// Defaults, each with its source.
namespace contact_defaults {
// LS-DYNA *CONTROL_CONTACT SLSFAC default: penalty = 0.1 K A^2 / V (LS-DYNA Theory Manual,
// "Sliding interfaces: penalty method"). The thesis used the same zeta = 0.1 for bone-flesh
// (model-spec.md section 8).
inline constexpr double penalty_scale = 0.1;
// LS-DYNA *CONTACT optional card A: SOFSCL default 0.1 (soft constraint, SOFT = 1).
inline constexpr double soft_scale = 0.1;
// A node deeper behind a segment than this fraction of the segment's size is not caught by it
// (it belongs to another part of the surface). legsim choice, like LS-DYNA's PENMAX default for
// solids (0.5 of the element thickness is a common practice value): placeholder.
inline constexpr double max_depth_fraction = 0.5;
// Search margin as a fraction of the mean segment size: legsim choice (placeholder), see
// search.hpp.
inline constexpr double search_margin_fraction = 0.25;
}  // namespace contact_defaults

enum class ContactLaw {
  penalty,      // k = scale * K A^2 / V (solid segments) or scale * K A / diagonal (shells)
  soft,         // LS-DYNA SOFT = 1: k = max(penalty, soft_scale * m / dt0^2)
  force_curve,  // force per slave node vs penetration, from a curve
  gap_stress,   // F = A [sigma(lambda / t) + c d(lambda / t)/dt], lambda measured from the gap
};

enum class InitialPenetration { remove, ignore };

// One side of an interface. Surfaces come from parts (exterior faces of their solids, their
// shells, including rigid parts) and segment sets; nodes lists add slave nodes without segments.
struct ContactSide {
  std::vector<int64_t> parts;     // part ids
  std::vector<int> segment_sets;  // indices into Model::segment_sets
  std::vector<int32_t> nodes;     // node indices (slave nodes of a node-to-surface contact)
  double thickness = -1;         // SST/MST: shell thickness for the offset, m; < 0: from the shells
  double stiffness_scale = 1.0;  // SFS/SFM
  // Shells as a one-sided surface, on the side their normal points to (a closed surface with
  // outward normals, such as a bone's cortex). Two-sided shells learn each node's side at first
  // sight, which is ambiguous for nodes that start on the shell (a flesh mesh built on it).
  bool one_sided_shells = false;
};

struct ContactDef {
  int64_t id = 0;
  std::string title;
  bool two_way = true;  // surface-to-surface (symmetric) or nodes-to-surface (slave -> master)
  ContactSide slave, master;
  ContactLaw law = ContactLaw::penalty;
  double penalty_scale = contact_defaults::penalty_scale;  // zeta of the thesis, SLSFAC
  double soft_scale = contact_defaults::soft_scale;        // SOFSCL
  // Penetration cap of the thesis bone-flesh law: force stays at k * cap_factor * te beyond
  // lambda = cap_factor * te (te the segment's element thickness); 0: no cap.
  double cap_factor = 0;
  int curve = -1;                  // index into Model::curves: force (N) vs penetration (m) or
                                   // stress (Pa) vs relative penetration (gap_stress)
  double curve_scale = 1.0;        // ordinate scale of the curve
  double gap = 0;                  // gap_stress: distance at which the force starts, m
  double reference_thickness = 0;  // gap_stress: t of lambda / t, m; 0: the gap
  double rate_damping = 0;         // gap_stress: Pa s, stress per rate of relative penetration
  double viscous_damping = 0;      // fraction of critical damping (VDC / 100)
  double static_friction = 0, dynamic_friction = 0;  // FS, FD
  double friction_decay = 0;       // DC, s/m: mu = FD + (FS - FD) exp(-DC |v|) while sliding
  double birth = 0, death = 1e30;  // s
  InitialPenetration initial = InitialPenetration::remove;
  double max_depth_fraction = contact_defaults::max_depth_fraction;
  SourceLocation where;
};

}  // namespace legsim
