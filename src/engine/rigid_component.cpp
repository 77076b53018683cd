#include "engine/rigid_component.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "engine/solver.hpp"
#include "rigid/dense.hpp"
#include "rigid/joint_rows.hpp"
#include "rigid/mass_properties.hpp"
#include "rigid/restraint.hpp"
#include "rigid/rotation.hpp"

namespace legsim {

using rigid::JointEval;
using rigid::JointLocal;
using rigid::Pose;
using rigid::Quat;
using rigid::Row;

namespace {

constexpr double kMaxRotationPerStep = 0.1;  // rad, see forces()

const char* dof_name(int k) {
  static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  return names[k];
}

Vec3 node_pos(const Model& m, int32_t i) {
  return {m.nodes.x[i], m.nodes.y[i], m.nodes.z[i]};
}

// *MAT_RIGID CON1 / CON2 codes (LS-DYNA Keyword User's Manual, *MAT_020): 1 x, 2 y, 3 z, 4 x+y,
// 5 y+z, 6 z+x, 7 all.
uint8_t rigid_code_mask(int64_t code) {
  static const uint8_t m[8] = {0, 1, 2, 4, 3, 6, 5, 7};
  return code >= 0 && code <= 7 ? m[code] : 0;
}

// Lumped nodal masses of the deformable elements (an eighth of a hexahedron, a quarter of a
// quadrilateral shell, as the solver lumps them): the point masses of nodal rigid bodies.
std::vector<double> deformable_lumped_masses(const Model& m) {
  std::vector<double> out(m.nodes.size(), 0.0);
  for (size_t e = 0; e < m.hexes.size(); ++e) {
    const int p = m.part_index(m.hexes.part_id[e]);
    const Material& mat = m.materials[m.parts[p].material];
    if (mat.kind == MaterialKind::rigid) continue;
    Vec3 c[8];
    for (int k = 0; k < 8; ++k) c[k] = node_pos(m, m.hexes.nodes[e][k]);
    rigid::MassAccumulator acc;
    acc.add_hex(c, mat.density);
    for (int k = 0; k < 8; ++k) out[m.hexes.nodes[e][k]] += acc.mass() / 8.0;
  }
  for (size_t e = 0; e < m.shells.size(); ++e) {
    const int p = m.part_index(m.shells.part_id[e]);
    const Material& mat = m.materials[m.parts[p].material];
    if (mat.kind == MaterialKind::rigid || m.parts[p].section < 0) continue;
    const auto& n = m.shells.nodes[e];
    const auto& te = m.shells.thickness[e];
    const double t = te[0] > 0 ? 0.25 * (te[0] + te[1] + te[2] + te[3])
                               : m.sections[m.parts[p].section].thickness;
    rigid::MassAccumulator acc;
    acc.add_triangle(node_pos(m, n[0]), node_pos(m, n[1]), node_pos(m, n[2]), mat.density * t);
    if (n[3] != n[2])
      acc.add_triangle(node_pos(m, n[0]), node_pos(m, n[2]), node_pos(m, n[3]), mat.density * t);
    const int nn = n[3] != n[2] ? 4 : 3;
    for (int k = 0; k < nn; ++k) out[n[k]] += acc.mass() / nn;
  }
  return out;
}

// The nodes of a body other than its reference node, in a fixed order, each once.
std::vector<int32_t> body_member_nodes(const Model& m, const RigidBodyDef& b) {
  std::vector<int32_t> out;
  auto in_body = [&](int64_t pid) {
    return std::find(b.parts.begin(), b.parts.end(), pid) != b.parts.end();
  };
  for (size_t e = 0; e < m.hexes.size(); ++e)
    if (in_body(m.hexes.part_id[e]))
      out.insert(out.end(), m.hexes.nodes[e].begin(), m.hexes.nodes[e].end());
  for (size_t e = 0; e < m.shells.size(); ++e)
    if (in_body(m.shells.part_id[e]))
      out.insert(out.end(), m.shells.nodes[e].begin(), m.shells.nodes[e].end());
  out.insert(out.end(), b.nodes.begin(), b.nodes.end());
  out.insert(out.end(), b.extra.begin(), b.extra.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void compute_mass_properties(Model& m, RigidBodyDef& b, const std::vector<double>& lumped) {
  rigid::MassAccumulator acc;
  auto in_body = [&](int64_t pid) {
    return std::find(b.parts.begin(), b.parts.end(), pid) != b.parts.end();
  };
  for (size_t e = 0; e < m.hexes.size(); ++e) {
    if (!in_body(m.hexes.part_id[e])) continue;
    const Part& p = m.parts[m.part_index(m.hexes.part_id[e])];
    Vec3 c[8];
    for (int k = 0; k < 8; ++k) c[k] = node_pos(m, m.hexes.nodes[e][k]);
    const double v = acc.add_hex(c, m.materials[p.material].density);
    if (!(v > 0))
      throw InputError(
          e < m.hexes.where.size() ? m.hexes.where[e] : b.where,
          fmt::format("solid element {} of rigid part {} has a non-positive volume ({:.3e} m^3): "
                      "check its node order",
                      m.hexes.id[e], p.id, v));
  }
  for (size_t e = 0; e < m.shells.size(); ++e) {
    if (!in_body(m.shells.part_id[e])) continue;
    const Part& p = m.parts[m.part_index(m.shells.part_id[e])];
    double t = 0;
    const auto& te = m.shells.thickness[e];
    if (te[0] > 0)
      t = 0.25 * (te[0] + te[1] + te[2] + te[3]);
    else if (p.section >= 0)
      t = m.sections[p.section].thickness;
    if (!(t > 0))
      throw InputError(
          p.where, fmt::format("rigid part {}: shell element {} has no thickness (expected a shell "
                               "section with a thickness > 0, or *PART_INERTIA)",
                               p.id, m.shells.id[e]));
    const auto& n = m.shells.nodes[e];
    const double rho_a = m.materials[p.material].density * t;
    acc.add_triangle(node_pos(m, n[0]), node_pos(m, n[1]), node_pos(m, n[2]), rho_a);
    if (n[3] != n[2])
      acc.add_triangle(node_pos(m, n[0]), node_pos(m, n[2]), node_pos(m, n[3]), rho_a);
  }
  for (int32_t i : b.nodes) acc.add_point(node_pos(m, i), lumped[i]);
  if (b.given_inertia) {
    b.mass_used = b.mass;
    b.cg_used = b.cg;
    b.inertia_used = b.inertia;
  } else {
    b.mass_used = acc.mass();
    b.cg_used = acc.cg();
    b.inertia_used = acc.inertia_about_cg();
  }
  if (!(b.mass_used > 0))
    throw InputError(
        b.where, fmt::format("rigid body {}: its mass is {} kg; expected > 0 (give its elements a "
                             "density, or give mass, cg and inertia)",
                             b.id, b.mass_used));
  if (!rigid::inertia_ok(b.inertia_used))
    throw InputError(
        b.where,
        fmt::format("rigid body {}: the inertia tensor is not positive definite (a body of "
                    "fewer than three non-collinear mass points?): give its inertia",
                    b.id));
}

}  // namespace

void finalize_rigid(Model& m) {
  RigidModel& rm = m.rigid;
  if (rm.finalized) return;
  const bool any_rigid_part = std::any_of(m.parts.begin(), m.parts.end(), [&](const Part& p) {
    return p.material >= 0 && m.materials[p.material].kind == MaterialKind::rigid;
  });
  if (rm.bodies.empty() && rm.joints.empty() && !any_rigid_part) return;
  // Every rigid part not named by a body becomes a body of its own, with the part's id.
  for (const Part& p : m.parts) {
    if (m.materials[p.material].kind != MaterialKind::rigid) continue;
    bool named = false;
    for (auto& b : rm.bodies)
      named |= std::find(b.parts.begin(), b.parts.end(), p.id) != b.parts.end();
    if (named) continue;
    // A *PART_INERTIA may have created the body already under the part id with no parts.
    int bi = rm.body_index(p.id);
    if (bi >= 0 && rm.bodies[bi].parts.empty()) {
      rm.bodies[bi].parts.push_back(p.id);
      continue;
    }
    if (bi >= 0)
      throw InputError(
          p.where, fmt::format("rigid part {}: a rigid body with id {} exists already and does not "
                               "contain this part",
                               p.id, p.id));
    RigidBodyDef b;
    b.id = p.id;
    b.name = p.name;
    b.parts = {p.id};
    b.where = p.where;
    rm.bodies.push_back(b);
  }
  for (const auto& rc : m.rigid_constraints) {
    if (rc.cmo == -1)
      throw InputError(
          rc.where,
          fmt::format("*MAT_RIGID {}: CMO = -1 (constraints in a local coordinate system) is "
                      "not supported; expected CMO 0 or 1",
                      rc.material_id));
    const uint8_t mask =
        static_cast<uint8_t>(rigid_code_mask(rc.con1) | (rigid_code_mask(rc.con2) << 3));
    if (rc.con1 < 0 || rc.con1 > 7 || rc.con2 < 0 || rc.con2 > 7)
      throw InputError(
          rc.where, fmt::format("*MAT_RIGID {}: expected CON1 and CON2 codes in 0..7 (got {}, {})",
                                rc.material_id, rc.con1, rc.con2));
    for (auto& b : rm.bodies)
      for (int64_t pid : b.parts)
        if (m.parts[m.part_index(pid)].material_id == rc.material_id) b.fixed |= mask;
  }
  // Checks, then mass properties and reference nodes.
  std::map<int64_t, int> ids;
  for (auto& b : rm.bodies) {
    if (b.id <= 0)
      throw InputError(b.where, fmt::format("rigid body: expected an id > 0, got {}", b.id));
    if (!ids.emplace(b.id, 0).second)
      throw InputError(b.where, fmt::format("rigid body {} is defined twice", b.id));
    for (int64_t pid : b.parts) {
      const int p = m.part_index(pid);
      if (p < 0)
        throw InputError(b.where, fmt::format("rigid body {}: part {} is not defined", b.id, pid));
      if (m.materials[m.parts[p].material].kind != MaterialKind::rigid)
        throw InputError(
            b.where,
            fmt::format("rigid body {}: part {} is not of rigid material (nodes of a deformable "
                        "part join a body as a nodal rigid body: 'nodes')",
                        b.id, pid));
    }
    for (auto* list : {&b.nodes, &b.extra})
      for (int32_t i : *list)
        if (i < 0 || static_cast<size_t>(i) >= m.nodes.size())
          throw InputError(b.where,
                           fmt::format("rigid body {}: a node index is out of range", b.id));
  }
  const std::vector<double> lumped = deformable_lumped_masses(m);
  std::map<int32_t, int64_t> owner;
  for (auto& b : rm.bodies) {
    compute_mass_properties(m, b, lumped);
    for (int32_t i : body_member_nodes(m, b)) {
      auto [it, fresh] = owner.emplace(i, b.id);
      if (!fresh)
        throw InputError(
            b.where,
            fmt::format("node {} belongs to rigid bodies {} and {}: a node may move with one "
                        "body only (join the bodies, or connect them by a joint)",
                        m.nodes.id[i], it->second, b.id));
    }
  }
  int64_t next_id = 1;
  for (int64_t id : m.nodes.id) next_id = std::max(next_id, id + 1);
  for (auto& b : rm.bodies) {
    const int64_t nid = b.reference_node_id > 0 ? b.reference_node_id : next_id++;
    if (b.reference_node_id > 0 && m.node_index(nid) >= 0)
      throw InputError(
          b.where,
          fmt::format("rigid body {}: reference node id {} is taken by another node", b.id, nid));
    b.reference_node = static_cast<int32_t>(m.nodes.size());
    m.nodes.add(nid, b.cg_used.x, b.cg_used.y, b.cg_used.z);
    owner.emplace(b.reference_node, b.id);
    m.index_nodes();
  }
  // Nodal conditions on body nodes would overwrite the body's motion: SPCs are dropped with a
  // warning (LS-DYNA ignores them too), prescribed nodal motion is an error.
  for (auto& c : m.constraints) {
    const size_t before = c.nodes.size();
    std::erase_if(c.nodes, [&](int32_t i) { return owner.count(i) > 0; });
    if (c.nodes.size() != before)
      m.warnings.push_back(
          fmt::format("{} constrained node(s) lie on rigid bodies; their nodal constraints are "
                      "ignored (constrain the body instead)",
                      before - c.nodes.size()));
  }
  for (const auto& pm : m.prescribed)
    for (int32_t i : pm.nodes)
      if (owner.count(i))
        throw InputError(
            fmt::format("prescribed motion of node {}: the node is on rigid body {}; prescribe the "
                        "motion of a joint instead",
                        m.nodes.id[i], owner[i]));
  // Joints: bodies by id or by node.
  std::map<int64_t, int> jids;
  for (auto& j : rm.joints) {
    if (!jids.emplace(j.id, 0).second)
      throw InputError(j.where, fmt::format("joint {} is defined twice", j.id));
    auto body_of_node = [&](int32_t n, const char* which) -> int {
      auto it = owner.find(n);
      if (it == owner.end())
        throw InputError(j.where, fmt::format("joint {}: node {} ({}) is not on a rigid body", j.id,
                                              m.nodes.id[n], which));
      return rm.body_index(it->second);
    };
    if (j.node_a >= 0) {
      j.a = body_of_node(j.node_a, "body A");
      j.b = j.node_b >= 0 ? body_of_node(j.node_b, "body B") : -1;
    } else {
      // Body id 0 is the ground, on either side (a frame fixed to the ground: body_a = 0).
      for (auto [id, idx] : {std::pair{j.body_a, &j.a}, std::pair{j.body_b, &j.b}}) {
        *idx = id == 0 ? -1 : rm.body_index(id);
        if (id != 0 && *idx < 0)
          throw InputError(j.where,
                           fmt::format("joint {}: rigid body {} is not defined", j.id, id));
      }
    }
    if (j.a == j.b)
      throw InputError(
          j.where,
          j.a < 0
              ? fmt::format("joint {}: both ends are the ground; expected a rigid body on at "
                            "least one side",
                            j.id)
              : fmt::format("joint {}: both ends are on rigid body {}", j.id, rm.bodies[j.a].id));
    if (j.axis_from_nodes) {
      const auto& an = j.axis_nodes;
      j.point = node_pos(m, j.node_a);
      // N3 - N1 is the axis (on A); a universal joint's second axis is N4 - N2 (on B); the
      // third point N5 of translational and locking joints fixes the frame's x axis.
      if (an[0] >= 0) {
        const Vec3 ax = node_pos(m, an[0]) - j.point;
        if (!(norm(ax) > 0))
          throw InputError(j.where, fmt::format("joint {}: nodes N1 and N3 coincide", j.id));
        j.axis = ax;
      }
      if (j.kind == JointKind::universal && an[1] >= 0)
        j.axis2 = node_pos(m, an[1]) - node_pos(m, j.node_b);
      else if (an[2] >= 0)
        j.axis2 = node_pos(m, an[2]) - j.point;
    }
    if (!(norm(j.axis) > 0))
      throw InputError(j.where, fmt::format("joint {}: the axis has zero length", j.id));
    j.axis = normalized(j.axis);
    Vec3 x2 = j.axis2 - dot(j.axis2, j.axis) * j.axis;
    if (!(norm(x2) > 1e-9 * (1 + norm(j.axis2)))) {
      // Any direction normal to the axis: the global axis least aligned with it.
      const Vec3 e = std::abs(j.axis.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      x2 = e - dot(e, j.axis) * j.axis;
      if (j.kind == JointKind::universal)
        throw InputError(
            j.where,
            fmt::format("joint {}: a universal joint needs a second axis normal to the first",
                        j.id));
    }
    j.axis2 = normalized(x2);
    const uint8_t fixed = rigid::constrained_dofs(j.kind);
    for (const auto& r : j.restraints) {
      if (r.dof < 0 || r.dof > 5)
        throw InputError(r.where, fmt::format("joint {}: restraint dof out of range", j.id));
      if (fixed & (1u << r.dof))
        throw InputError(
            r.where,
            fmt::format("joint {}: a {} joint constrains dof {}; a restraint needs a free dof",
                        j.id, to_string(j.kind), dof_name(r.dof)));
      for (int c : {r.curve, r.unload_curve})
        if (c >= static_cast<int>(m.curves.size()))
          throw InputError(r.where,
                           fmt::format("joint {}: a restraint curve is not defined", j.id));
      if ((std::isfinite(r.stop_min) || std::isfinite(r.stop_max)) && !(r.stop_stiffness > 0))
        throw InputError(r.where, fmt::format("joint {}: stops need a stop stiffness > 0", j.id));
      if (r.stop_min > r.stop_max)
        throw InputError(r.where, fmt::format("joint {}: stop_min > stop_max", j.id));
      if (r.damping < 0 || r.friction < 0 || r.stiffness < 0 || r.hysteresis_slope < 0)
        throw InputError(
            r.where,
            fmt::format("joint {}: stiffness, hysteresis slope, damping and friction must be "
                        ">= 0",
                        j.id));
      // As for the discrete laws (discrete/validate.cpp): a hysteresis slope below the unloading
      // function's slope would create energy on every load cycle.
      if (r.unload_curve >= 0 && r.hysteresis_slope > 0 &&
          r.hysteresis_slope < m.curves[r.unload_curve].max_slope())
        throw InputError(
            r.where,
            fmt::format("joint {}: the hysteresis slope ({:.6g}) is below the steepest slope of "
                        "the unloading curve ({:.6g}): every load cycle would create energy",
                        j.id, r.hysteresis_slope, m.curves[r.unload_curve].max_slope()));
    }
    for (const auto& mo : j.motions) {
      if (mo.dof < 0 || mo.dof > 5 || (fixed & (1u << mo.dof)))
        throw InputError(
            mo.where,
            fmt::format("joint {}: prescribed motion needs a free dof of the {} joint (got {})",
                        j.id, to_string(j.kind),
                        mo.dof >= 0 && mo.dof <= 5 ? dof_name(mo.dof) : "?"));
      if (mo.curve < 0 || mo.curve >= static_cast<int>(m.curves.size()))
        throw InputError(mo.where, fmt::format("joint {}: the motion curve is not defined", j.id));
    }
  }
  for (int64_t id : rm.history_bodies)
    if (rm.body_index(id) < 0)
      throw InputError(fmt::format("history output of rigid body {}: no such body", id));
  rm.finalized = true;
}

namespace {

// A row of the constraint system: the rate J v of one constrained coordinate and its target.
struct ConstraintRow {
  int a = -1, b = -1;  // body indices, -1: ground
  Vec3 la, aa, lb, ab;
  double target = 0;
  int joint = -1;  // -1: a body's own constraint
  bool rotational = false;
  Vec3 dir;  // force (translational) or moment (rotational) direction on B
};

struct BodyRt {
  double mass = 0;
  Mat3 jinv_body;  // inverse inertia in the body frame (the global axes at t = 0)
  Mat3 j_body;
  Vec3 x, x0, v, w, l;  // CG, velocity and angular velocity (t(n-1/2) / t(n+1/2)), angular momentum
  Quat q;
  Mat3 r = Mat3::identity();
  Vec3 x_next;
  Quat q_next;
  Mat3 winv_half;  // inverse inertia in global axes at the mid-step orientation
  Vec3 v_star, l_star, v_old, w_old, l_old;
  Vec3 acc, alpha;
  Vec3 f_ext, t_ext;  // restraint forces of the force stage, global
  uint8_t fixed = 0;
  size_t n0 = 0, n1 = 0;  // range in the node arrays
};

struct RestraintRt {
  rigid::HysteresisLaw law;
  rigid::HysteresisState hist;
  double q_prev = 0, f_spring = 0, f_dissipative = 0;
};

struct JointRt {
  JointLocal local;
  JointEval eval;
  uint8_t fixed = 0;
  double angle = 0, angle_wrapped = 0;  // continuous angle about z (revolute, cylindrical)
  std::vector<RestraintRt> restraints;
  Vec3 cforce, cmoment;  // constraint part of the reaction on B at B's joint point, global
  double max_violation_m = 0, max_violation_rad = 0;
};

class RigidComponent : public Component {
 public:
  explicit RigidComponent(const Model& m) : defs_(m.rigid) {}
  std::string name() const override { return "rigid"; }

  void initialize(const Model& m, State& s) override {
    const size_t nb = defs_.bodies.size();
    bodies_.resize(nb);
    s.bodies.resize(nb);
    for (size_t bi = 0; bi < nb; ++bi) {
      const RigidBodyDef& d = defs_.bodies[bi];
      BodyRt& b = bodies_[bi];
      b.mass = d.mass_used;
      b.j_body = d.inertia_used;
      b.jinv_body = rigid::inverse(d.inertia_used);
      b.x = b.x0 = d.cg_used;
      b.fixed = d.fixed;
      // Initial velocity: the body's own, else the first initial-velocity entry touching it.
      Vec3 v = d.velocity, w = d.angular_velocity;
      std::vector<int32_t> members = body_member_nodes(m, d);
      members.push_back(d.reference_node);
      if (!d.given_velocity) {
        for (const auto& iv : m.initial_velocities) {
          bool hit = iv.all;
          for (int32_t i : iv.nodes)
            hit |=
                std::binary_search(members.begin(), members.end() - 1, i) || i == d.reference_node;
          if (!hit) continue;
          w = iv.angular_velocity;
          v = iv.velocity + cross(w, b.x - iv.centre);
          break;
        }
      }
      for (int k = 0; k < 3; ++k) {
        if (b.fixed & (1u << k)) v[k] = 0;
        if (b.fixed & (8u << k)) w[k] = 0;
      }
      b.v = v;
      b.w = w;
      b.l = d.inertia_used * w;
      b.n0 = nodes_.size();
      for (int32_t i : members) {
        nodes_.push_back(i);
        local_.push_back(node_pos(m, i) - b.x);
        // Any positive mass turns the nodal acceleration back into the net force; the body's
        // own mass is its reference node's, which is also what a spring on it sees.
        double mu = s.mass[i] > 0 ? s.mass[i] : b.mass / static_cast<double>(members.size());
        if (i == d.reference_node) mu = b.mass;
        s.mass[i] = mu;
        node_mass_.push_back(mu);
        s.mass0[i] = 0;  // gravity acts on the body as a whole
        const Vec3 vi = v + cross(w, local_.back());
        s.vx[i] = vi.x;
        s.vy[i] = vi.y;
        s.vz[i] = vi.z;
        vold_.push_back(vi);
      }
      b.n1 = nodes_.size();
      RigidBodyState& p = s.bodies[bi];
      p.name = d.name;
      p.id = d.id;
      p.node = d.reference_node;
      p.position = b.x;
      p.velocity = v;
      p.angular_velocity = w;
    }
    joints_.resize(defs_.joints.size());
    for (size_t ji = 0; ji < joints_.size(); ++ji) {
      const JointDef& d = defs_.joints[ji];
      JointRt& j = joints_[ji];
      j.fixed = rigid::constrained_dofs(d.kind);
      Mat3
          frame;  // x = axis2, y = z x x, z = axis (global, t = 0; body frames are global at t = 0)
      const Vec3 z = d.axis, x = d.axis2, y = cross(z, x);
      for (int r = 0; r < 3; ++r) {
        frame(r, 0) = x[r];
        frame(r, 1) = y[r];
        frame(r, 2) = z[r];
      }
      const Vec3 pa = d.node_a >= 0 ? node_pos(m, d.node_a) : d.point;
      const Vec3 pb = d.node_b >= 0 ? node_pos(m, d.node_b) : d.point;
      j.local.ra = d.a >= 0 ? pa - bodies_[d.a].x : pa;
      j.local.rb = d.b >= 0 ? pb - bodies_[d.b].x : pb;
      j.local.fa = frame;
      j.local.fb = frame;
      for (const auto& r : d.restraints) {
        RestraintRt rt;
        rt.law.stiffness = r.stiffness;
        rt.law.load = r.curve >= 0 ? &m.curves[r.curve] : nullptr;
        rt.law.unload = r.unload_curve >= 0 ? &m.curves[r.unload_curve] : nullptr;
        rt.law.hysteresis_slope = r.hysteresis_slope;
        j.restraints.push_back(rt);
      }
    }
    const size_t max_rows = 6 * nb + 7 * joints_.size();
    rows_.reserve(max_rows);
    k_.assign(max_rows * max_rows, 0.0);
    factor_.assign(max_rows * max_rows, 0.0);
    rhs_.assign(max_rows, 0.0);
    scratch_.assign(3 * max_rows, 0.0);
    for (size_t ji = 0; ji < joints_.size(); ++ji) evaluate(ji);
    for (auto& j : joints_) j.angle = j.angle_wrapped = j.eval.dof[5].c;
  }

  void forces(const Model&, State& s) override {
    if (!started_) {
      // Nodal initial conditions ran after initialize(): the body's own field wins.
      for (size_t bi = 0; bi < bodies_.size(); ++bi) set_node_velocities(s, bi);
    }
    for (auto& b : bodies_) b.f_ext = b.t_ext = {};
    dt_stable_ = {};
    double work = 0;
    for (size_t ji = 0; ji < joints_.size(); ++ji) {
      evaluate(ji);
      JointRt& j = joints_[ji];
      const JointDef& d = defs_.joints[ji];
      // Continuous angle about the joint axis: unwrap the atan2 angle.
      const double a = j.eval.dof[5].c;
      double da = a - j.angle_wrapped;
      while (da > std::numbers::pi) da -= 2 * std::numbers::pi;
      while (da < -std::numbers::pi) da += 2 * std::numbers::pi;
      j.angle += da;
      j.angle_wrapped = a;
      // Largest violation of the constrained coordinates at this state.
      for (int k = 0; k < 6; ++k) {
        if (!(j.fixed & (1u << k))) continue;
        if (k < 3)
          j.max_violation_m = std::max(j.max_violation_m, std::abs(j.eval.dof[k].c));
        else
          j.max_violation_rad = std::max(j.max_violation_rad, std::abs(j.eval.dof[k].c));
      }
      if (d.kind == JointKind::universal)
        j.max_violation_rad = std::max(j.max_violation_rad, std::abs(j.eval.universal.c));
      for (size_t ri = 0; ri < j.restraints.size(); ++ri) {
        const JointRestraint& r = d.restraints[ri];
        RestraintRt& rt = j.restraints[ri];
        const Row& row = j.eval.dof[r.dof];
        const double q = coordinate(ji, r.dof);
        const double rate = row_rate(row, d.a, d.b, false);
        double fs = rigid::hysteresis_force(rt.law, q, rt.hist);
        if (q > r.stop_max) fs += r.stop_stiffness * (q - r.stop_max);
        if (q < r.stop_min) fs += r.stop_stiffness * (q - r.stop_min);
        const double meff = effective_mass(row, d.a, d.b);
        double ff = 0;
        if (r.friction > 0 && s.dt > 0) {
          // Coulomb friction, capped at what stops the relative motion within one step.
          ff = std::min(r.friction, meff * std::abs(rate) / s.dt) * (rate > 0   ? 1.0
                                                                     : rate < 0 ? -1.0
                                                                                : 0.0);
        }
        const double fd = r.damping * rate + ff;
        if (started_) work += 0.5 * (rt.f_spring + fs) * (q - rt.q_prev);
        rt.q_prev = q;
        rt.f_spring = fs;
        rt.f_dissipative = fd;
        apply_generalized(row, d.a, d.b, -(fs + fd));
        // Stable step of the restraint as a spring-damper on the joint's effective mass.
        const double k =
            rt.law.slope() +
            (std::isfinite(r.stop_min) || std::isfinite(r.stop_max) ? r.stop_stiffness : 0);
        if (k > 0 && meff > 0) {
          const double wn = std::sqrt(k / meff), zeta = r.damping / (2 * std::sqrt(k * meff));
          limit_step(2.0 / wn * (std::sqrt(1 + zeta * zeta) - zeta), "joint", d.id);
        } else if (r.damping > 0 && meff > 0) {
          limit_step(2.0 * meff / r.damping, "joint", d.id);
        }
      }
    }
    s.internal_pending += work;
    // Accuracy limit, not stability: the mid-step orientation iteration and the linearised joint
    // rows assume a small rotation per step; 0.1 rad keeps their error below 1e-3 of the step's.
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      const double w = norm(bodies_[bi].w);
      if (w > 0) limit_step(kMaxRotationPerStep / w, "body", defs_.bodies[bi].id);
    }
    started_ = true;
  }

  StepLimit stable_timestep(const Model&, const State&) const override { return dt_stable_; }

  void constrain_velocities(const Model& m, State& s, double dta) override {
    const double dt = s.dt;
    const Vec3 g = m.controls.gravity;
    double ext = 0;
    // Net force and moment on each body, then the free update.
    for (BodyRt& b : bodies_) {
      Vec3 f = b.f_ext + b.mass * g, t = b.t_ext;
      for (size_t k = b.n0; k < b.n1; ++k) {
        const int32_t i = nodes_[k];
        const Vec3 fi{s.mass[i] * s.ax[i], s.mass[i] * s.ay[i], s.mass[i] * s.az[i]};
        f += fi;
        t += cross(Vec3{s.x[i], s.y[i], s.z[i]} - b.x, fi);
        if (s.rotations) t += Vec3{s.mx[i], s.my[i], s.mz[i]};
      }
      b.v_old = b.v;
      b.w_old = b.w;
      b.l_old = b.l;
      b.v_star = b.v + (dta / b.mass) * f;
      b.l_star = b.l + dta * t;
      ext += dta * dot(b.mass * g, b.v);  // completed below with the new velocity
      // Mid-step orientation for w = R J^-1 R^T L: the implicit midpoint rule, by fixed-point
      // iteration (contracts at rate |w| dt / 2).
      Vec3 w = b.w;
      Mat3 rh = b.r;
      for (int it = 0; it < 4; ++it) {
        rh = rigid::to_matrix(rigid::normalized(rigid::exp_map(0.5 * dt * w) * b.q));
        w = rh * (b.jinv_body * transpose_times(rh, b.l_star));
      }
      b.winv_half = rh * b.jinv_body * transpose(rh);
      b.w = w;
      b.v = b.v_star;
      b.l = b.l_star;
    }
    solve_constraints(m, s, dta, dt);
    double ke = 0, nodal_ke = 0, damp_fix = 0;
    // The global mass damping as the solver applied it this step (with its time factor).
    const double c =
        m.controls.mass_damping * (m.controls.mass_damping_curve >= 0
                                       ? m.curves[m.controls.mass_damping_curve].eval(s.time)
                                       : 1.0);
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      BodyRt& b = bodies_[bi];
      ext += dta * dot(b.mass * g, b.v);
      b.acc = (b.v - b.v_old) / dta;
      b.alpha = (b.w - b.w_old) / dta;
      b.x_next = b.x + dt * b.v;
      b.q_next = rigid::normalized(rigid::exp_map(dt * b.w) * b.q);
      // Kinetic energy at t(n) in the solver's form, m v(n-1/2).v(n+1/2) / 2.
      ke += 0.5 * b.mass * dot(b.v_old, b.v) + 0.25 * (dot(b.w_old, b.l) + dot(b.w, b.l_old));
      for (size_t k = b.n0; k < b.n1; ++k) {
        const int32_t i = nodes_[k];
        const Vec3 vo = vold_[k];
        set_node_velocity(s, bi, k);
        const Vec3 vn{s.vx[i], s.vy[i], s.vz[i]};
        nodal_ke += 0.5 * s.mass[i] * dot(vo, vn);
        if (s.rotations) nodal_ke += 0.5 * s.inertia[i] * dot(b.w_old, b.w);
        const Vec3 vm = 0.5 * (vo + vn);
        damp_fix += c * dta * s.mass[i] * dot(vm, vm);
        vold_[k] = vn;
        // Nodal accelerations of the rigid motion, for sensors and outputs.
        const Vec3 r = rigid::to_matrix(b.q) * local_[k];
        const Vec3 ai = b.acc + cross(b.alpha, r) + cross(b.w, cross(b.w, r));
        s.ax[i] = ai.x;
        s.ay[i] = ai.y;
        s.az[i] = ai.z;
        if (s.rotations) {
          s.wx[i] = b.w.x;
          s.wy[i] = b.w.y;
          s.wz[i] = b.w.z;
        }
      }
    }
    // Restraint damping and friction: their work over the step, at the step-average rates.
    double diss = 0;
    for (size_t ji = 0; ji < joints_.size(); ++ji) {
      const JointDef& d = defs_.joints[ji];
      for (size_t ri = 0; ri < joints_[ji].restraints.size(); ++ri) {
        const Row& row = joints_[ji].eval.dof[d.restraints[ri].dof];
        diss += dta * joints_[ji].restraints[ri].f_dissipative * 0.5 *
                (row_rate(row, d.a, d.b, false) + row_rate(row, d.a, d.b, true));
      }
    }
    s.energy.damping += diss;
    // The solver counts the body nodes' kinetic energy and mass damping with their nodal masses:
    // the body's own values replace those.
    s.energy.damping -= damp_fix;
    s.energy.external_work += 0.5 * ext;
    body_ke_ = ke - nodal_ke;
  }

  void update_positions(const Model&, State& s, double) override {
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      BodyRt& b = bodies_[bi];
      b.x = b.x_next;
      b.q = b.q_next;
      b.r = rigid::to_matrix(b.q);
      for (size_t k = b.n0; k < b.n1; ++k) {
        const int32_t i = nodes_[k];
        const Vec3 p = b.x + b.r * local_[k];
        s.x[i] = p.x;
        s.y[i] = p.y;
        s.z[i] = p.z;
      }
      RigidBodyState& o = s.bodies[bi];
      o.position = b.x;
      o.rotation = b.r;
      o.velocity = b.v + 0.5 * s.dt * b.acc;
      o.angular_velocity = b.w + 0.5 * s.dt * b.alpha;
      o.acceleration = b.acc;
      o.angular_acceleration = b.alpha;
    }
  }

  double kinetic_energy(const Model&, const State&) const override {
    return started_ ? body_ke_ : initial_ke();
  }

  void add_channels(const Model&, std::vector<Channel>& out) override {
    const char* ax[3] = {"x", "y", "z"};
    for (int64_t id : defs_.history_bodies) {
      const int bi = defs_.body_index(id);
      for (int c = 0; c < 3; ++c)
        out.push_back({fmt::format("body{}_d{}", id, ax[c]), "m", "CG displacement, global axes",
                       [this, bi, c](const Model&, const State&) {
                         return bodies_[bi].x[c] - bodies_[bi].x0[c];
                       }});
      for (int c = 0; c < 3; ++c)
        out.push_back({fmt::format("body{}_v{}", id, ax[c]), "m/s", "CG velocity, global axes",
                       [bi, c](const Model&, const State& s) { return s.bodies[bi].velocity[c]; }});
      for (int c = 0; c < 3; ++c)
        out.push_back(
            {fmt::format("body{}_a{}", id, ax[c]), "m/s^2", "CG acceleration, global axes",
             [bi, c](const Model&, const State& s) { return s.bodies[bi].acceleration[c]; }});
      for (int c = 0; c < 3; ++c)
        out.push_back(
            {fmt::format("body{}_w{}", id, ax[c]), "rad/s", "angular velocity, global axes",
             [bi, c](const Model&, const State& s) { return s.bodies[bi].angular_velocity[c]; }});
    }
    for (size_t ji = 0; ji < joints_.size(); ++ji) {
      const JointDef& d = defs_.joints[ji];
      static const char* frames[4] = {"global axes", "body A axes", "body B axes",
                                      "joint axes (fixed to body A)"};
      const std::string conv =
          fmt::format("force and moment on body B through the joint at B's joint point, {}",
                      frames[static_cast<int>(d.output_frame)]);
      for (int c = 0; c < 6; ++c)
        out.push_back({fmt::format("joint{}_{}{}", d.id, c < 3 ? "F" : "M", ax[c % 3]),
                       c < 3 ? "N" : "N m", conv,
                       [this, ji, c](const Model&, const State&) { return reaction(ji)[c]; }});
      // The running maxima of the violation: their peak in summary.json's channel statistics is
      // the largest violation of the run, whatever the output interval.
      out.push_back(
          {fmt::format("joint{}_max_violation", d.id), "m",
           "largest translational violation so far",
           [this, ji](const Model&, const State&) { return joints_[ji].max_violation_m; }});
      out.push_back({fmt::format("joint{}_max_violation_rot", d.id), "rad",
                     "largest rotational violation so far", [this, ji](const Model&, const State&) {
                       return joints_[ji].max_violation_rad;
                     }});
      if (!(joints_[ji].fixed & (1u << 5)))
        out.push_back({fmt::format("joint{}_angle", d.id), "rad",
                       "rotation of B relative to A about the joint z axis",
                       [this, ji](const Model&, const State&) { return coordinate(ji, 5); }});
      if (!(joints_[ji].fixed & (1u << 2)))
        out.push_back({fmt::format("joint{}_disp", d.id), "m",
                       "translation of B relative to A along the joint z axis",
                       [this, ji](const Model&, const State&) { return coordinate(ji, 2); }});
    }
  }

  void summarize(const Model&, const State&,
                 std::vector<std::pair<std::string, double>>& out) const override {
    double vm = 0, vr = 0;
    for (size_t ji = 0; ji < joints_.size(); ++ji) {
      vm = std::max(vm, joints_[ji].max_violation_m);
      vr = std::max(vr, joints_[ji].max_violation_rad);
      out.push_back({fmt::format("joint{}_max_violation_m", defs_.joints[ji].id),
                     joints_[ji].max_violation_m});
      out.push_back({fmt::format("joint{}_max_violation_rad", defs_.joints[ji].id),
                     joints_[ji].max_violation_rad});
    }
    out.push_back({"rigid_bodies", static_cast<double>(bodies_.size())});
    out.push_back({"joints", static_cast<double>(joints_.size())});
    out.push_back({"joint_max_violation_m", vm});
    out.push_back({"joint_max_violation_rad", vr});
  }

 private:
  // The smallest stable step of the joint restraints and the rotation limit, and what sets it.
  void limit_step(double dt, const char* what, int64_t id) {
    if (dt < dt_stable_.dt) dt_stable_ = {dt, what, id, -1};
  }
  Pose pose(int bi) const { return bi < 0 ? Pose{} : Pose{bodies_[bi].x, bodies_[bi].r}; }

  void evaluate(size_t ji) {
    const JointDef& d = defs_.joints[ji];
    rigid::evaluate_joint(d.kind, pose(d.a), pose(d.b), joints_[ji].local, joints_[ji].eval);
  }

  // The joint coordinate of a free dof (the continuous angle about z for revolute/cylindrical).
  double coordinate(size_t ji, int dof) const {
    const JointDef& d = defs_.joints[ji];
    if (dof == 5 && (d.kind == JointKind::revolute || d.kind == JointKind::cylindrical))
      return joints_[ji].angle;
    return joints_[ji].eval.dof[dof].c;
  }

  // Rate of a row with the bodies' velocities (old: the previous half step).
  double row_rate(const Row& r, int a, int b, bool old) const {
    double v = 0;
    if (a >= 0) {
      const BodyRt& x = bodies_[a];
      v += dot(r.la, old ? x.v_old : x.v) + dot(r.aa, old ? x.w_old : x.w);
    }
    if (b >= 0) {
      const BodyRt& x = bodies_[b];
      v += dot(r.lb, old ? x.v_old : x.v) + dot(r.ab, old ? x.w_old : x.w);
    }
    return v;
  }

  // 1 / (J W J^T): the mass a force along the coordinate moves (orientation at t(n)).
  double effective_mass(const Row& r, int a, int b) const {
    double inv = 0;
    for (int side = 0; side < 2; ++side) {
      const int bi = side ? b : a;
      if (bi < 0) continue;
      const BodyRt& x = bodies_[bi];
      const Vec3& l = side ? r.lb : r.la;
      const Vec3& an = side ? r.ab : r.aa;
      const Mat3 winv = x.r * x.jinv_body * transpose(x.r);
      inv += dot(l, l) / x.mass + dot(an, winv * an);
    }
    return inv > 0 ? 1.0 / inv : 0.0;
  }

  void apply_generalized(const Row& r, int a, int b, double f) {
    if (a >= 0) {
      bodies_[a].f_ext += f * r.la;
      bodies_[a].t_ext += f * r.aa;
    }
    if (b >= 0) {
      bodies_[b].f_ext += f * r.lb;
      bodies_[b].t_ext += f * r.ab;
    }
  }

  void push_row(int a, int b, const Row& r, double target, int joint, bool rot, const Vec3& dir) {
    ConstraintRow c;
    c.a = a;
    c.b = b;
    c.la = r.la;
    c.aa = r.aa;
    c.lb = r.lb;
    c.ab = r.ab;
    c.target = target;
    c.joint = joint;
    c.rotational = rot;
    c.dir = dir;
    rows_.push_back(c);
  }

  void solve_constraints(const Model& m, State& s, double dta, double dt) {
    rows_.clear();
    const double t_next = s.time + dt, t_half = s.time + 0.5 * dt;
    for (size_t bi = 0; bi < bodies_.size(); ++bi) {
      const BodyRt& b = bodies_[bi];
      for (int k = 0; k < 6; ++k) {
        if (!(b.fixed & (1u << k))) continue;
        Row r;
        Vec3 e;
        e[k % 3] = 1;
        if (k < 3)
          r.lb = e;
        else
          r.ab = e;
        // Translations return to their initial value; rotations are held at their rate.
        const double target = k < 3 ? -(b.x[k] - b.x0[k]) / dt : 0.0;
        push_row(-1, static_cast<int>(bi), r, target, -1, k >= 3, e);
      }
    }
    for (size_t ji = 0; ji < joints_.size(); ++ji) {
      const JointDef& d = defs_.joints[ji];
      const JointRt& j = joints_[ji];
      for (int k = 0; k < 6; ++k) {
        if (!(j.fixed & (1u << k))) continue;
        const Row& r = j.eval.dof[k];
        push_row(d.a, d.b, r, -r.c / dt, static_cast<int>(ji), k >= 3, j.eval.frame.col(k % 3));
      }
      if (d.kind == JointKind::universal)
        push_row(d.a, d.b, j.eval.universal, -j.eval.universal.c / dt, static_cast<int>(ji), true,
                 j.eval.universal.ab);
      for (const JointMotion& mo : d.motions) {
        if (t_next < mo.birth || s.time > mo.death) continue;
        const Row& r = j.eval.dof[mo.dof];
        const Curve& cv = m.curves[mo.curve];
        double target = 0;
        switch (mo.kind) {
          case JointMotionKind::displacement:
            target = (mo.scale * cv.eval(t_next) - coordinate(ji, mo.dof)) / dt;
            break;
          case JointMotionKind::velocity:
            target = mo.scale * cv.eval(t_half);
            break;
          case JointMotionKind::acceleration:
            target = row_rate(r, d.a, d.b, true) + dta * mo.scale * cv.eval(s.time);
            break;
        }
        push_row(d.a, d.b, r, target, static_cast<int>(ji), mo.dof >= 3,
                 j.eval.frame.col(mo.dof % 3));
      }
    }
    for (auto& j : joints_) j.cforce = j.cmoment = {};
    const size_t n = rows_.size();
    if (n == 0) return;
    // K = J W J^T with W the inverse mass and mid-step inverse inertia of each body.
    auto w_times = [&](const ConstraintRow& r, int side, Vec3& dv, Vec3& dl) {
      const Vec3& l = side ? r.lb : r.la;
      const Vec3& an = side ? r.ab : r.aa;
      const int bi = side ? r.b : r.a;
      dv = l / bodies_[bi].mass;
      dl = bodies_[bi].winv_half * an;
    };
    for (size_t p = 0; p < n; ++p) {
      const ConstraintRow& rp = rows_[p];
      for (size_t q = 0; q <= p; ++q) {
        const ConstraintRow& rq = rows_[q];
        double kpq = 0;
        for (int sp = 0; sp < 2; ++sp) {
          const int bp = sp ? rp.b : rp.a;
          if (bp < 0) continue;
          for (int sq = 0; sq < 2; ++sq) {
            const int bq = sq ? rq.b : rq.a;
            if (bq != bp) continue;
            Vec3 dv, dl;
            w_times(rq, sq, dv, dl);
            kpq += dot(sp ? rp.lb : rp.la, dv) + dot(sp ? rp.ab : rp.aa, dl);
          }
        }
        k_[p * n + q] = k_[q * n + p] = kpq;
      }
      rhs_[p] = rp.target - row_rate_rows(rp);
    }
    rigid::solve_psd(n, k_.data(), factor_.data(), rhs_.data(), scratch_.data());
    double work = 0;
    for (size_t p = 0; p < n; ++p) {
      const ConstraintRow& r = rows_[p];
      const double lam = rhs_[p];
      for (int side = 0; side < 2; ++side) {
        const int bi = side ? r.b : r.a;
        if (bi < 0) continue;
        BodyRt& b = bodies_[bi];
        const Vec3 dp = lam * (side ? r.lb : r.la), dl = lam * (side ? r.ab : r.aa);
        b.v += dp / b.mass;
        b.l += dl;
        b.w = b.winv_half * b.l;
      }
      if (r.joint >= 0) {
        if (r.rotational)
          joints_[r.joint].cmoment += (lam / dta) * r.dir;
        else
          joints_[r.joint].cforce += (lam / dta) * r.dir;
      }
    }
    // The constraint impulses' work, with the step-average velocities: near zero for workless
    // joints, the input of prescribed motion.
    for (const BodyRt& b : bodies_) {
      const Vec3 dp = b.mass * (b.v - b.v_star), dl = b.l - b.l_star;
      work += dot(dp, 0.5 * (b.v + b.v_old)) + dot(dl, 0.5 * (b.w + b.w_old));
    }
    s.energy.external_work += work;
  }

  Vec3 restraint_force_only(const JointRt& j, bool force) const {
    Vec3 out;
    const JointDef& d = defs_.joints[&j - joints_.data()];
    for (size_t ri = 0; ri < j.restraints.size(); ++ri) {
      const int dof = d.restraints[ri].dof;
      const double f = -(j.restraints[ri].f_spring + j.restraints[ri].f_dissipative);
      if (force && dof < 3) out += f * j.eval.frame.col(dof);
      if (!force && dof >= 3) out += f * j.eval.frame.col(dof - 3);
    }
    return out;
  }

  double row_rate_rows(const ConstraintRow& r) const {
    double v = 0;
    if (r.a >= 0) v += dot(r.la, bodies_[r.a].v) + dot(r.aa, bodies_[r.a].w);
    if (r.b >= 0) v += dot(r.lb, bodies_[r.b].v) + dot(r.ab, bodies_[r.b].w);
    return v;
  }

  // Node k of body bi: the velocity that lands it exactly on its place at t(n+1).
  void set_node_velocity(State& s, size_t bi, size_t k) {
    const BodyRt& b = bodies_[bi];
    const int32_t i = nodes_[k];
    const Vec3 p = b.x_next + rigid::to_matrix(b.q_next) * local_[k];
    s.vx[i] = (p.x - s.x[i]) / s.dt;
    s.vy[i] = (p.y - s.y[i]) / s.dt;
    s.vz[i] = (p.z - s.z[i]) / s.dt;
  }

  void set_node_velocities(State& s, size_t bi) {
    const BodyRt& b = bodies_[bi];
    for (size_t k = b.n0; k < b.n1; ++k) {
      const int32_t i = nodes_[k];
      const Vec3 v = b.v + cross(b.w, b.r * local_[k]);
      s.vx[i] = v.x;
      s.vy[i] = v.y;
      s.vz[i] = v.z;
      vold_[k] = v;
    }
  }

  // Before the first step: the bodies' kinetic energy less what the solver counts on their nodes.
  double initial_ke() const {
    double ke = 0;
    for (const BodyRt& b : bodies_) {
      ke += 0.5 * b.mass * dot(b.v, b.v) + 0.5 * dot(b.w, b.l);
      for (size_t k = b.n0; k < b.n1; ++k) {
        const Vec3 v = vold_[k];
        ke -= 0.5 * node_mass_[k] * dot(v, v);
      }
    }
    return ke;
  }

  // Reaction of joint ji in its output frame: force then moment.
  std::array<double, 6> reaction(size_t ji) const {
    const JointDef& d = defs_.joints[ji];
    const JointRt& j = joints_[ji];
    Mat3 r = Mat3::identity();
    if (d.output_frame == JointFrame::body_a && d.a >= 0) r = bodies_[d.a].r;
    if (d.output_frame == JointFrame::body_b && d.b >= 0) r = bodies_[d.b].r;
    if (d.output_frame == JointFrame::joint) r = j.eval.frame;
    const Vec3 f = transpose_times(r, j.cforce + restraint_force_only(j, true));
    const Vec3 mo = transpose_times(r, j.cmoment + restraint_force_only(j, false));
    return {f.x, f.y, f.z, mo.x, mo.y, mo.z};
  }

  const RigidModel& defs_;
  std::vector<BodyRt> bodies_;
  std::vector<JointRt> joints_;
  std::vector<int32_t> nodes_;
  std::vector<Vec3> local_;  // node offsets from the CG in the body frame
  std::vector<Vec3> vold_;   // node velocities of the previous half step
  std::vector<double> node_mass_;
  std::vector<ConstraintRow> rows_;
  std::vector<double> k_, factor_, rhs_, scratch_;
  StepLimit dt_stable_;
  double body_ke_ = 0;
  bool started_ = false;
};

}  // namespace

std::unique_ptr<Component> make_rigid_component(const Model& model) {
  if (model.rigid.bodies.empty()) return nullptr;
  return std::make_unique<RigidComponent>(model);
}

}  // namespace legsim
