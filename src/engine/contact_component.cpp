#include "engine/contact_component.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "contact/geometry.hpp"
#include "contact/law.hpp"
#include "contact/search.hpp"
#include "engine/solver.hpp"
#include "fe/hex8.hpp"

namespace legsim {

namespace {

using contact::BucketGrid;
using contact::FrictionState;

// Below this many slave nodes a parallel region costs more than it saves.
constexpr size_t kParallelSlaves = 1024;
// Slave nodes per task of the evaluation loop (see forces()).
constexpr size_t kSlaveTask = 64;
// Projection tolerance (barycentric units) past a segment's edges; see contact/geometry.hpp.
constexpr double kEdgeTolerance = 1e-3;
// Slack on the closing a node can make in one step, as a fraction of the segment size (round-off,
// the segment's own motion over the step).
constexpr double kSuddenTolerance = 1e-3;

struct Seg {
  std::array<int32_t, 4> n{};
  bool tri = false;
  bool two_sided = false;  // shells: both sides are contact surfaces
  double offset = 0;       // half the shell thickness, m
  double k = 0;            // penalty stiffness (scale * K A^2 / V or scale * K A / diagonal), N/m
  double te = 0;           // element thickness (V / A or the shell thickness), m
  double size = 0;         // sqrt(area), m
};

struct Surface {
  std::vector<Seg> segs;
  std::vector<int32_t> nodes;  // the side's slave nodes, sorted
  std::vector<double> area;    // tributary area per node, m^2
  std::vector<double> k;       // smallest stiffness of the node's own segments (inf: none), N/m
  std::vector<double> offset;  // the node's own shell offset, m
  double mean_size = 0;
};

struct Pass {
  int slave = 0, master = 1;  // sides
  // Search: candidate segments of each slave node (compressed rows), valid within the margin.
  std::vector<double> boxes;
  BucketGrid grid;
  std::vector<int64_t> cand_start;
  std::vector<int32_t> cand;
  // Per slave node.
  std::vector<int8_t> side;  // two-sided segments: the side the node came from (+1/-1, 0 unknown)
  // Accepted penetration, m: the initial one (option ignore) and any found suddenly during the
  // run; the force acts on the penetration beyond it, and it shrinks as the node backs out.
  std::vector<double> pen0;
  std::vector<double> lam_prev;  // effective penetration of the last cycle (0: not in contact), m
  std::vector<double> sudden;    // penetration accepted this cycle, m
  std::vector<FrictionState> fric;
  std::vector<int32_t> hit;  // contact segment this cycle, -1 none
  std::vector<std::array<double, 4>> w;
  std::vector<Vec3> force;  // on the slave node, N
  // This cycle's friction work and the work the interface absorbed (force against the relative
  // velocity) per slave node, J: summed in node order after the parallel loop.
  std::vector<double> friction_work, absorbed;
  // Area of the slave node facing the master: sum of A n / nodes over its solid faces (turned
  // with the surface at each search), plus its shell faces' area (two-sided).
  std::vector<Vec3> area_vec;
  std::vector<double> area_shell;
};

struct Interface {
  const ContactDef* def = nullptr;
  Surface surf[2];
  std::vector<Pass> passes;
  contact::LawParams law;
  contact::FrictionParams friction;
  double margin = 0, travel = 0;
  double soft_k_per_mass = 0;  // SOFT = 1: soft_scale / dt0^2
  // Outputs.
  Vec3 resultant[2];
  int64_t active = 0, max_active = 0, rebuilds = 0;
  double friction_work = 0, peak_force = 0;
  double absorbed =
      0;  // work absorbed by the interface: stored, dissipated; < 0 if it creates energy
  int64_t init_count = 0, init_node = -1;
  int64_t sudden_count = 0;  // penetrations found at depth during the run (accepted, force-free)
  double sudden_depth = 0;
  double init_depth = 0;
  Vec3 init_where;
};

double bulk_modulus_of_part(const Model& m, int64_t part_id, const ContactDef& d) {
  const int p = m.part_index(part_id);
  const Material& mat = m.materials[m.parts[p].material];
  const double K = mat.youngs > 0 ? mat.bulk_modulus() : 0.0;
  if (!(K > 0) && (d.law == ContactLaw::penalty || d.law == ContactLaw::soft))
    throw InputError(d.where,
                     fmt::format("contact {}: part {} has no elastic moduli, so the penalty "
                                 "stiffness K A^2 / V is undefined; give its material E and nu "
                                 "or use a force curve law",
                                 d.id, part_id));
  return K;
}

bool alive(const Interface& in, double t) {
  return t >= in.def->birth && t <= in.def->death;
}

Vec3 pos(const State& s, int32_t i) {
  return {s.x[i], s.y[i], s.z[i]};
}
Vec3 vel(const State& s, int32_t i) {
  return {s.vx[i], s.vy[i], s.vz[i]};
}

class ContactComponent final : public Component {
 public:
  explicit ContactComponent(const Model& m) { ifaces_.resize(m.contacts.size()); }
  std::string name() const override { return "contact"; }

  void initialize(const Model& m, State& s) override {
    for (size_t c = 0; c < m.contacts.size(); ++c) {
      Interface& in = ifaces_[c];
      const ContactDef& d = m.contacts[c];
      in.def = &d;
      build_surface(m, s, d, d.slave, in.surf[0], true);
      build_surface(m, s, d, d.master, in.surf[1], false);
      in.passes.resize(d.two_way ? 2 : 1);
      for (size_t p = 0; p < in.passes.size(); ++p) {
        Pass& ps = in.passes[p];
        ps.slave = static_cast<int>(p);
        ps.master = 1 - ps.slave;
        const size_t ns = in.surf[ps.slave].nodes.size();
        ps.side.assign(ns, 0);
        ps.pen0.assign(ns, 0.0);
        ps.lam_prev.assign(ns, 0.0);
        ps.sudden.assign(ns, 0.0);
        ps.fric.assign(ns, FrictionState{});
        ps.hit.assign(ns, -1);
        ps.w.assign(ns, {});
        ps.force.assign(ns, Vec3{});
        ps.friction_work.assign(ns, 0.0);
        ps.absorbed.assign(ns, 0.0);
        ps.area_vec.assign(ns, Vec3{});
        ps.area_shell.assign(ns, 0.0);
        ps.cand_start.assign(ns + 1, 0);
        ps.boxes.assign(6 * in.surf[ps.master].segs.size(), 0.0);
      }
      in.law.kind = d.law;
      in.law.curve = d.curve >= 0 ? &m.curves[d.curve] : nullptr;
      in.law.curve_scale = d.curve_scale;
      in.law.thickness = d.reference_thickness > 0 ? d.reference_thickness : d.gap;
      in.law.rate_damping = d.rate_damping;
      in.law.viscous_fraction = d.viscous_damping;
      in.friction = {d.static_friction, d.dynamic_friction, d.friction_decay};
      in.margin = contact_defaults::search_margin_fraction *
                  std::max(in.surf[0].mean_size, in.surf[1].mean_size);
    }
    for (size_t c = 0; c < ifaces_.size(); ++c)
      for (size_t p = 0; p < ifaces_[c].passes.size(); ++p) {
        const size_t ns = ifaces_[c].surf[ifaces_[c].passes[p].slave].nodes.size();
        slaves_ += ns;
        for (size_t j = 0; j < ns; j += kSlaveTask)
          tasks_.push_back({c, p, j, std::min(ns, j + kSlaveTask)});
      }
    // The nodes any interface touches, in increasing order: forces gather there in fixed order.
    std::set<int32_t> all;
    for (const auto& in : ifaces_)
      for (const auto& sf : in.surf)
        for (const auto& sg : sf.segs) all.insert(sg.n.begin(), sg.n.end());
    for (const auto& in : ifaces_)
      for (const auto& sf : in.surf) all.insert(sf.nodes.begin(), sf.nodes.end());
    nodes_.assign(all.begin(), all.end());
    compact_.assign(s.nodes(), -1);
    for (size_t u = 0; u < nodes_.size(); ++u) compact_[nodes_[u]] = static_cast<int32_t>(u);
    fc_.assign(3 * nodes_.size(), 0.0);
    fold_.assign(3 * nodes_.size(), 0.0);
    xold_.assign(3 * nodes_.size(), 0.0);
    initial_penetrations(m, s);
    for (size_t u = 0; u < nodes_.size(); ++u) {
      xold_[3 * u] = s.x[nodes_[u]];
      xold_[3 * u + 1] = s.y[nodes_[u]];
      xold_[3 * u + 2] = s.z[nodes_[u]];
    }
  }

  void forces(const Model& m, State& s) override {
    if (!timestep_ready_) prepare_timestep(m, s);
    // Largest nodal speed: bounds how far nodes moved relative to each other since the search.
    double vmax = 0;
    for (int32_t i : nodes_)
      vmax = std::max(vmax, s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
    vmax = std::sqrt(vmax);
    std::fill(fc_.begin(), fc_.end(), 0.0);
    for (auto& in : ifaces_) {
      in.travel += vmax * s.dt_prev;
      in.resultant[0] = in.resultant[1] = Vec3{};
      in.active = 0;
      if (!alive(in, s.time)) {
        for (auto& ps : in.passes) std::fill(ps.hit.begin(), ps.hit.end(), -1);
        continue;
      }
      // Relative motion is at most twice the largest speed: rebuild before it uses up the margin.
      if (in.rebuilds == 0 || 2.0 * in.travel > in.margin) rebuild(in, s);
    }
    // The slave nodes of all interfaces and passes in one loop of fixed-size tasks, dealt out
    // round-robin: most nodes of a surface are far from contact and cost a candidate loop, the few
    // in contact cost projections, and the many small cartilage interfaces would each be too small
    // for a parallel loop of their own. Every node writes only its own slots.
    const size_t nt = tasks_.size();
#pragma omp parallel for schedule(static, 1) if (slaves_ > kParallelSlaves)
    for (size_t t = 0; t < nt; ++t) {
      const Task& k = tasks_[t];
      Interface& in = ifaces_[k.iface];
      if (!alive(in, s.time)) continue;
      evaluate(in, in.passes[k.pass], m, s, k.begin, k.end);
    }
    for (auto& in : ifaces_) {
      if (!alive(in, s.time)) continue;
      for (auto& ps : in.passes) book(in, ps);
      gather(in);
      in.max_active = std::max(in.max_active, in.active);
      in.peak_force = std::max(in.peak_force, norm(in.resultant[0]));
    }
    // Work of the contact forces over the step just taken (trapezoidal, like the element work),
    // then the forces go to the load-path arrays.
    double work = 0;
    for (size_t u = 0; u < nodes_.size(); ++u) {
      const int32_t i = nodes_[u];
      const double dx = s.x[i] - xold_[3 * u], dy = s.y[i] - xold_[3 * u + 1],
                   dz = s.z[i] - xold_[3 * u + 2];
      work += 0.5 * ((fold_[3 * u] + fc_[3 * u]) * dx + (fold_[3 * u + 1] + fc_[3 * u + 1]) * dy +
                     (fold_[3 * u + 2] + fc_[3 * u + 2]) * dz);
      xold_[3 * u] = s.x[i];
      xold_[3 * u + 1] = s.y[i];
      xold_[3 * u + 2] = s.z[i];
      s.cx[i] += fc_[3 * u];
      s.cy[i] += fc_[3 * u + 1];
      s.cz[i] += fc_[3 * u + 2];
    }
    fold_.swap(fc_);
    energy_ -= work;
  }

  StepLimit stable_timestep(const Model&, const State&) const override {
    return dt_;
  }

  // The energy stored and dissipated in contact up to t(n): booked here because the solver sets
  // the other energies of t(n) in this stage (forces() has already moved on to t(n+1)).
  void constrain_velocities(const Model&, State& s, double) override {
    s.energy.contact = energy_booked_;
    energy_booked_ = energy_;
  }

  void add_channels(const Model& m, std::vector<Channel>& out) override {
    const char* axes[3] = {"x", "y", "z"};
    for (size_t c = 0; c < ifaces_.size(); ++c) {
      const int64_t id = m.contacts[c].id;
      const char* side_name[2] = {"slave", "master"};
      for (int sd = 0; sd < 2; ++sd) {
        for (int k = 0; k < 3; ++k)
          out.push_back({fmt::format("contact{}_{}_F{}", id, side_name[sd], axes[k]), "N",
                         fmt::format("contact force on the {} side, global axes", side_name[sd]),
                         [this, c, sd, k](const Model&, const State&) {
                           return ifaces_[c].resultant[sd][k];
                         }});
        out.push_back(
            {fmt::format("contact{}_{}_F", id, side_name[sd]), "N",
             fmt::format("magnitude of the contact force on the {} side", side_name[sd]),
             [this, c, sd](const Model&, const State&) { return norm(ifaces_[c].resultant[sd]); }});
      }
      out.push_back({fmt::format("contact{}_nodes", id), "1", "slave nodes in contact (all passes)",
                     [this, c](const Model&, const State&) {
                       return static_cast<double>(ifaces_[c].active);
                     }});
    }
  }

  void summarize(const Model& m, const State&,
                 std::vector<std::pair<std::string, double>>& out) const override {
    for (size_t c = 0; c < ifaces_.size(); ++c) {
      const Interface& in = ifaces_[c];
      const std::string p = fmt::format("contact{}_", m.contacts[c].id);
      out.push_back({p + "initial_penetrations", static_cast<double>(in.init_count)});
      out.push_back({p + "initial_max_depth_m", in.init_depth});
      out.push_back({p + "sudden_penetrations", static_cast<double>(in.sudden_count)});
      out.push_back({p + "sudden_max_depth_m", in.sudden_depth});
      out.push_back({p + "initial_max_node", static_cast<double>(in.init_node)});
      out.push_back({p + "initial_max_x_m", in.init_where.x});
      out.push_back({p + "initial_max_y_m", in.init_where.y});
      out.push_back({p + "initial_max_z_m", in.init_where.z});
      out.push_back({p + "max_nodes_in_contact", static_cast<double>(in.max_active)});
      out.push_back({p + "peak_force_N", in.peak_force});
      out.push_back({p + "friction_energy_J", in.friction_work});
      out.push_back({p + "absorbed_energy_J", in.absorbed});
      out.push_back({p + "search_rebuilds", static_cast<double>(in.rebuilds)});
    }
    out.push_back({"contact_timestep_s", dt_.dt});
  }

 private:
  void build_surface(const Model& m, const State& s, const ContactDef& d, const ContactSide& side,
                     Surface& sf, bool is_slave) {
    std::set<int64_t> parts(side.parts.begin(), side.parts.end());
    auto add_solid_face = [&](const std::array<int32_t, 4>& n, const std::array<int32_t, 8>& hex,
                              int64_t part) {
      Seg g;
      g.n = n;
      g.tri = contact::is_triangle(n);
      double xe[8], ye[8], ze[8];
      for (int k = 0; k < 8; ++k) {
        xe[k] = s.x[hex[k]];
        ye[k] = s.y[hex[k]];
        ze[k] = s.z[hex[k]];
      }
      const double V = std::abs(hex_volume_exact(xe, ye, ze));
      std::array<Vec3, 4> p;
      for (int k = 0; k < 4; ++k) p[k] = pos(s, n[k]);
      const double A = contact::segment_area(p, g.tri);
      const double K = bulk_modulus_of_part(m, part, d);
      g.k = V > 0 ? d.penalty_scale * K * A * A / V : 0.0;
      g.te = A > 0 ? V / A : 0.0;
      g.size = std::sqrt(A);
      sf.segs.push_back(g);
    };
    auto add_shell = [&](size_t e) {
      Seg g;
      g.n = m.shells.nodes[e];
      g.tri = contact::is_triangle(g.n);
      g.two_sided = !side.one_sided_shells;
      const int p = m.part_index(m.shells.part_id[e]);
      double t = side.thickness;
      if (t < 0) {
        double tn = 0;
        for (double v : m.shells.thickness[e]) tn += v;
        const int sec = m.parts[p].section;
        t = tn > 0 ? tn / 4.0 : (sec >= 0 ? m.sections[sec].thickness : 0.0);
      }
      std::array<Vec3, 4> x;
      for (int k = 0; k < 4; ++k) x[k] = pos(s, g.n[k]);
      const double A = contact::segment_area(x, g.tri);
      const double diag = g.tri
                              ? std::max({norm(x[1] - x[0]), norm(x[2] - x[1]), norm(x[0] - x[2])})
                              : std::max(norm(x[2] - x[0]), norm(x[3] - x[1]));
      const double K = bulk_modulus_of_part(m, m.shells.part_id[e], d);
      g.k = diag > 0 ? d.penalty_scale * K * A / diag : 0.0;
      g.offset = 0.5 * t;
      g.te = t;
      g.size = std::sqrt(A);
      sf.segs.push_back(g);
    };
    if (!parts.empty()) {
      std::vector<std::array<int32_t, 8>> conn;
      std::vector<size_t> elem;
      for (size_t e = 0; e < m.hexes.size(); ++e)
        if (parts.count(m.hexes.part_id[e])) {
          conn.push_back(m.hexes.nodes[e]);
          elem.push_back(e);
        }
      for (const auto& f : contact::exterior_faces(conn, s.x.data(), s.y.data(), s.z.data()))
        add_solid_face(f.nodes, conn[f.element], m.hexes.part_id[elem[f.element]]);
      for (size_t e = 0; e < m.shells.size(); ++e)
        if (parts.count(m.shells.part_id[e])) add_shell(e);
    }
    if (!side.segment_sets.empty()) {
      // The element a segment belongs to gives its stiffness and its outside.
      std::vector<std::vector<int32_t>> hex_of(m.nodes.size()), shell_of(m.nodes.size());
      for (size_t e = 0; e < m.hexes.size(); ++e)
        for (int32_t i : m.hexes.nodes[e]) hex_of[i].push_back(static_cast<int32_t>(e));
      for (size_t e = 0; e < m.shells.size(); ++e)
        for (int32_t i : m.shells.nodes[e]) shell_of[i].push_back(static_cast<int32_t>(e));
      auto owns = [](const auto& en, const std::array<int32_t, 4>& n) {
        for (int32_t i : n)
          if (std::find(en.begin(), en.end(), i) == en.end()) return false;
        return true;
      };
      for (int si : side.segment_sets) {
        const SegmentSet& set = m.segment_sets[si];
        for (const auto& n : set.segments) {
          int32_t owner = -1;
          for (int32_t e : hex_of[n[0]])
            if (owns(m.hexes.nodes[e], n)) {
              owner = e;
              break;
            }
          if (owner >= 0) {
            // Orient outward: the normal must point away from the element's centroid.
            std::array<int32_t, 4> nn = n;
            std::array<Vec3, 4> p;
            for (int k = 0; k < 4; ++k) p[k] = pos(s, nn[k]);
            Vec3 c{}, fc{};
            for (int32_t i : m.hexes.nodes[owner]) c += pos(s, i);
            for (const auto& q : p) fc += q;
            if (dot(contact::segment_normal(p, contact::is_triangle(nn)), fc / 4.0 - c / 8.0) < 0) {
              if (contact::is_triangle(nn))
                std::swap(nn[0], nn[1]);
              else
                std::swap(nn[1], nn[3]);
            }
            add_solid_face(nn, m.hexes.nodes[owner], m.hexes.part_id[owner]);
            continue;
          }
          for (int32_t e : shell_of[n[0]])
            if (owns(m.shells.nodes[e], n)) {
              owner = e;
              break;
            }
          if (owner < 0)
            throw InputError(
                d.where,
                fmt::format("contact {}: segment ({} {} {} {}) of segment set {} belongs "
                            "to no solid or shell element, so its stiffness and outside are "
                            "unknown",
                            d.id, m.nodes.id[n[0]], m.nodes.id[n[1]], m.nodes.id[n[2]],
                            m.nodes.id[n[3]], set.id));
          const size_t before = sf.segs.size();
          add_shell(static_cast<size_t>(owner));
          sf.segs[before].n = n;
        }
      }
    }
    std::map<int32_t, size_t> idx;
    std::set<int32_t> nodes(side.nodes.begin(), side.nodes.end());
    for (const auto& g : sf.segs) nodes.insert(g.n.begin(), g.n.end());
    sf.nodes.assign(nodes.begin(), nodes.end());
    for (size_t j = 0; j < sf.nodes.size(); ++j) idx[sf.nodes[j]] = j;
    sf.area.assign(sf.nodes.size(), 0.0);
    sf.k.assign(sf.nodes.size(), 1e300);
    sf.offset.assign(sf.nodes.size(), 0.0);
    double size_sum = 0;
    for (auto& g : sf.segs) {
      g.k *= side.stiffness_scale;
      std::array<Vec3, 4> p;
      for (int k = 0; k < 4; ++k) p[k] = pos(s, g.n[k]);
      const double A = contact::segment_area(p, g.tri);
      const int nn = g.tri ? 3 : 4;
      for (int k = 0; k < nn; ++k) {
        const size_t j = idx[g.n[k]];
        sf.area[j] += A / nn;
        sf.k[j] = std::min(sf.k[j], g.k);
        sf.offset[j] = std::max(sf.offset[j], g.offset);
      }
      size_sum += g.size;
    }
    sf.mean_size = sf.segs.empty() ? 0.0 : size_sum / static_cast<double>(sf.segs.size());
    (void)is_slave;
  }

  // Reach of a segment: how far from its plane a node can be caught (outside by the offsets and
  // the gap, inside by the depth limit).
  double reach(const Interface& in, const Seg& g, double slave_offset_max) const {
    const double outside =
        g.offset + slave_offset_max + (in.def->law == ContactLaw::gap_stress ? in.def->gap : 0.0);
    return std::max(outside, 0.0) + in.def->max_depth_fraction * g.size;
  }

  void rebuild(Interface& in, const State& s) {
    ++in.rebuilds;
    in.travel = 0;
    for (auto& ps : in.passes) {
      const Surface& ms = in.surf[ps.master];
      const Surface& ss = in.surf[ps.slave];
      double off_max = 0;
      for (double o : ss.offset) off_max = std::max(off_max, o);
      for (size_t g = 0; g < ms.segs.size(); ++g) {
        const Seg& sg = ms.segs[g];
        double* b = &ps.boxes[6 * g];
        b[0] = b[1] = b[2] = 1e300;
        b[3] = b[4] = b[5] = -1e300;
        for (int32_t i : sg.n) {
          const double p[3] = {s.x[i], s.y[i], s.z[i]};
          for (int k = 0; k < 3; ++k) {
            b[k] = std::min(b[k], p[k]);
            b[3 + k] = std::max(b[3 + k], p[k]);
          }
        }
        const double e = reach(in, sg, off_max) + in.margin;
        for (int k = 0; k < 3; ++k) {
          b[k] -= e;
          b[3 + k] += e;
        }
      }
      ps.grid.build(ps.boxes);
      std::fill(ps.area_vec.begin(), ps.area_vec.end(), Vec3{});
      std::fill(ps.area_shell.begin(), ps.area_shell.end(), 0.0);
      for (const Seg& sg : ss.segs) {
        std::array<Vec3, 4> x;
        for (int k = 0; k < 4; ++k) x[k] = pos(s, sg.n[k]);
        const int nn = sg.tri ? 3 : 4;
        const double A = contact::segment_area(x, sg.tri) / nn;
        const Vec3 a = A * contact::segment_normal(x, sg.tri);
        for (int k = 0; k < nn; ++k) {
          const size_t j = static_cast<size_t>(
              std::lower_bound(ss.nodes.begin(), ss.nodes.end(), sg.n[k]) - ss.nodes.begin());
          if (sg.two_sided)
            ps.area_shell[j] += A;
          else
            ps.area_vec[j] += a;
        }
      }
      const size_t ns = ss.nodes.size();
      auto own = [&](int32_t i, int32_t g) {
        const auto& n = ms.segs[g].n;
        return n[0] == i || n[1] == i || n[2] == i || n[3] == i;
      };
      // Two passes over the slaves (count, fill), each node writing only its own rows.
#pragma omp parallel for schedule(static) if (ns > kParallelSlaves)
      for (size_t j = 0; j < ns; ++j) {
        const int32_t i = ss.nodes[j];
        const double p[3] = {s.x[i], s.y[i], s.z[i]};
        int64_t c = 0;
        ps.grid.query(p, [&](int32_t g) { c += own(i, g) ? 0 : 1; });
        ps.cand_start[j + 1] = c;
      }
      ps.cand_start[0] = 0;
      for (size_t j = 0; j < ns; ++j) ps.cand_start[j + 1] += ps.cand_start[j];
      ps.cand.resize(static_cast<size_t>(ps.cand_start[ns]));
#pragma omp parallel for schedule(static) if (ns > kParallelSlaves)
      for (size_t j = 0; j < ns; ++j) {
        const int32_t i = ss.nodes[j];
        const double p[3] = {s.x[i], s.y[i], s.z[i]};
        int64_t k = ps.cand_start[j];
        ps.grid.query(p, [&](int32_t g) {
          if (!own(i, g)) ps.cand[k++] = g;
        });
      }
    }
  }

  // The closest segment a slave node is in contact with: penetration lambda (> 0 in contact) and
  // the normal pointing from the master towards the slave.
  struct Touch {
    int32_t seg = -1;
    double lambda = 0;
    Vec3 normal;
    std::array<double, 4> w{};
    int8_t side = 0;
  };

  Touch find_touch(const Interface& in, const Pass& ps, size_t j, const State& s) const {
    const Surface& ms = in.surf[ps.master];
    const Surface& ss = in.surf[ps.slave];
    const int32_t i = ss.nodes[j];
    const Vec3 p = pos(s, i);
    const double gap = in.def->law == ContactLaw::gap_stress ? in.def->gap : 0.0;
    Touch best;
    double best_abs = 1e300;
    for (int64_t c = ps.cand_start[j]; c < ps.cand_start[j + 1]; ++c) {
      const int32_t g = ps.cand[c];
      const Seg& sg = ms.segs[g];
      std::array<Vec3, 4> x;
      for (int k = 0; k < 4; ++k) x[k] = pos(s, sg.n[k]);
      // Most candidates are out of reach: a box test on the segment's corners, inflated by what
      // the segment can catch, rejects them before the projection (which is exact, and slower).
      const double r = sg.offset + ss.offset[j] + gap + in.def->max_depth_fraction * sg.size +
                       kEdgeTolerance * sg.size;
      bool near = true;
      for (int k = 0; k < 3 && near; ++k) {
        const double lo = std::min(std::min(x[0][k], x[1][k]), std::min(x[2][k], x[3][k]));
        const double hi = std::max(std::max(x[0][k], x[1][k]), std::max(x[2][k], x[3][k]));
        near = p[k] >= lo - r && p[k] <= hi + r;
      }
      if (!near) continue;
      const contact::Projection pr = contact::project(p, x, sg.tri, kEdgeTolerance);
      if (!pr.inside) continue;
      int8_t sd = 1;
      if (sg.two_sided) sd = ps.side[j] != 0 ? ps.side[j] : (pr.distance >= 0 ? 1 : -1);
      const double dd = sd * pr.distance;
      if (dd < -in.def->max_depth_fraction * sg.size)
        continue;  // far behind: another part of the surface
      if (std::abs(pr.distance) >= best_abs) continue;
      best_abs = std::abs(pr.distance);
      best.seg = g;
      best.lambda = sg.offset + ss.offset[j] + gap - dd;
      best.normal = static_cast<double>(sd) * pr.normal;
      best.w = pr.w;
      best.side = sg.two_sided ? (pr.distance >= 0 ? 1 : -1) : 0;
    }
    return best;
  }

  // Slave nodes [begin, end) of a pass: their touch, force and the work terms of the cycle.
  void evaluate(Interface& in, Pass& ps, const Model& m, State& s, size_t begin, size_t end) const {
    const Surface& ms = in.surf[ps.master];
    const Surface& ss = in.surf[ps.slave];
    const ContactDef& d = *in.def;
    const double dt = s.dt_prev;
    for (size_t j = begin; j < end; ++j) {
      const int32_t i = ss.nodes[j];
      ps.hit[j] = -1;
      ps.friction_work[j] = ps.absorbed[j] = ps.sudden[j] = 0.0;
      const double lam_prev = ps.lam_prev[j];
      ps.lam_prev[j] = 0.0;
      const Touch t = find_touch(in, ps, j, s);
      if (t.seg < 0) {
        ps.side[j] = 0;
        ps.fric[j] = {};
        ps.pen0[j] = 0;
        continue;
      }
      double lambda = t.lambda;
      if (ps.pen0[j] > 0) {
        if (lambda < ps.pen0[j]) ps.pen0[j] = std::max(lambda, 0.0);
        lambda -= ps.pen0[j];
      }
      if (!(lambda > 0)) {
        if (t.lambda < 0 && t.side != 0)
          ps.side[j] = t.side;  // clear of the shell: remember the side
        ps.fric[j] = {};
        continue;
      }
      if (ps.side[j] == 0 && t.side != 0) ps.side[j] = t.side;
      const Seg& sg = ms.segs[t.seg];
      Vec3 vm{};
      double mm = 0;
      bool master_free = false;
      for (int k = 0; k < 4; ++k) {
        if (t.w[k] == 0) continue;
        vm += t.w[k] * vel(s, sg.n[k]);
        const int32_t n = sg.n[k];
        if (s.mass[n] > 0 && (s.fixed[n] & (dof_x | dof_y | dof_z)) != (dof_x | dof_y | dof_z)) {
          mm += t.w[k] * s.mass[n];
          master_free = true;
        }
      }
      const double ms_mass = s.mass[i];
      const double meff = master_free ? ms_mass * mm / (ms_mass + mm) : ms_mass;
      const Vec3 vrel = vel(s, i) - vm;
      const double rate = -dot(vrel, t.normal);
      // A node cannot close in by more than its approach over the step: more means it was found
      // at depth (a segment switch at a convex edge, a surface it passed unseen). The excess is
      // accepted force-free, as LS-DYNA's IGNORE = 1 does during the run: a full-size force out of
      // nowhere would create energy.
      const double reach_step =
          lam_prev + 2.0 * std::max(rate, 0.0) * dt + kSuddenTolerance * ms.segs[t.seg].size;
      if (s.cycle > 0 && lambda > reach_step) {
        ps.sudden[j] = lambda - reach_step;
        ps.pen0[j] += ps.sudden[j];
        lambda = reach_step;
      }
      ps.lam_prev[j] = lambda;
      double k = std::min(sg.k, ss.k[j]);
      // Soft constraint on the lighter side (slave node or the master segment's weighted mass):
      // a light foam pad under a heavy flesh node would otherwise take a stiffness its own mass
      // cannot follow at the step, and limit the step of the whole model.
      if (d.law == ContactLaw::soft)
        k = std::max(
            k, in.soft_k_per_mass * (master_free && mm > 0 ? std::min(ms_mass, mm) : ms_mass));
      // The slave faces that look at the master carry the stress (side faces do not).
      const double area = std::max(0.0, -dot(ps.area_vec[j], t.normal)) + ps.area_shell[j];
      const contact::NormalForce nf =
          contact::normal_force(in.law, lambda, rate, k, d.cap_factor * sg.te, area, meff);
      const Vec3 vt = vrel - dot(vrel, t.normal) * t.normal;
      const double kt = contact::max_stiffness(in.law, k, area);
      ps.friction_work[j] = contact::update_friction(ps.fric[j], in.friction, t.normal, dt * vrel,
                                                     norm(vt), nf.force, kt);
      ps.hit[j] = t.seg;
      ps.w[j] = t.w;
      ps.force[j] = nf.force * t.normal + ps.fric[j].force;
      ps.absorbed[j] = -dot(ps.force[j], vrel) * dt;
    }
    (void)m;
  }

  // The pass's work terms of the cycle, summed in node order.
  static void book(Interface& in, const Pass& ps) {
    for (size_t j = 0; j < ps.hit.size(); ++j) {
      in.friction_work += ps.friction_work[j];
      in.absorbed += ps.absorbed[j];
      if (ps.sudden[j] > 0) {
        ++in.sudden_count;
        in.sudden_depth = std::max(in.sudden_depth, ps.sudden[j]);
      }
    }
  }

  void gather(Interface& in) {
    for (const auto& ps : in.passes) {
      const Surface& ms = in.surf[ps.master];
      const Surface& ss = in.surf[ps.slave];
      for (size_t j = 0; j < ss.nodes.size(); ++j) {
        if (ps.hit[j] < 0) continue;
        ++in.active;
        const Vec3 f = ps.force[j];
        const int32_t u = compact_[ss.nodes[j]];
        fc_[3 * u] += f.x;
        fc_[3 * u + 1] += f.y;
        fc_[3 * u + 2] += f.z;
        in.resultant[ps.slave] += f;
        const Seg& sg = ms.segs[ps.hit[j]];
        for (int k = 0; k < 4; ++k) {
          if (ps.w[j][k] == 0) continue;
          const int32_t um = compact_[sg.n[k]];
          const Vec3 fm = -ps.w[j][k] * f;
          fc_[3 * um] += fm.x;
          fc_[3 * um + 1] += fm.y;
          fc_[3 * um + 2] += fm.z;
          in.resultant[ps.master] += fm;
        }
      }
    }
  }

  // Found at start: reported, then removed by moving the slave nodes out along the normal (as the
  // thesis did) or accepted force-free.
  void initial_penetrations(const Model& m, State& s) {
    for (auto& in : ifaces_) {
      rebuild(in, s);
      for (int iter = 0; iter < 4; ++iter) {
        bool moved = false;
        for (auto& ps : in.passes) {
          const Surface& ss = in.surf[ps.slave];
          for (size_t j = 0; j < ss.nodes.size(); ++j) {
            const Touch t = find_touch(in, ps, j, s);
            if (t.seg < 0 || !(t.lambda > 1e-12 * std::max(in.surf[ps.master].mean_size, 1e-300)))
              continue;
            const int32_t i = ss.nodes[j];
            if (iter == 0) {
              ++in.init_count;
              if (t.lambda > in.init_depth) {
                in.init_depth = t.lambda;
                in.init_node = m.nodes.id[i];
                in.init_where = pos(s, i);
              }
            }
            if (in.def->initial == InitialPenetration::ignore) {
              ps.pen0[j] = t.lambda;
              continue;
            }
            s.x[i] += t.lambda * t.normal.x;
            s.y[i] += t.lambda * t.normal.y;
            s.z[i] += t.lambda * t.normal.z;
            moved = true;
          }
        }
        if (!moved) break;
      }
      in.rebuilds = 0;  // the first cycle searches again from the final positions
    }
  }

  // The contact springs' own step, 2 / omega with omega^2 = k (1/m_slave + 1/m_master), reduced
  // for damping (2 / omega (sqrt(1 + xi^2) - xi), Belytschko, Liu, Moran 2000, sec. 6.3) and by
  // 1/sqrt(2) because a contact node also carries its element stiffness.
  void prepare_timestep(const Model& m, const State& s) {
    timestep_ready_ = true;
    double dt0 = 1e30;
    for (const auto& b : s.hex_blocks)
      for (double v : b.dt_stable) dt0 = std::min(dt0, v);
    dt0 *= m.controls.timestep_scale;
    auto free = [&](int32_t n) {
      return s.mass[n] > 0 && (s.fixed[n] & (dof_x | dof_y | dof_z)) != (dof_x | dof_y | dof_z);
    };
    for (auto& in : ifaces_) {
      if (in.def->law == ContactLaw::soft && dt0 < 1e30)
        in.soft_k_per_mass = in.def->soft_scale / (dt0 * dt0);
      for (const auto& ps : in.passes) {
        const Surface& ms = in.surf[ps.master];
        const Surface& ss = in.surf[ps.slave];
        double kseg = 0, mmin = 1e300;
        for (const auto& g : ms.segs) {
          kseg = std::max(kseg, g.k);
          for (int32_t n : g.n)
            if (free(n)) mmin = std::min(mmin, s.mass[n]);
        }
        for (size_t j = 0; j < ss.nodes.size(); ++j) {
          const int32_t i = ss.nodes[j];
          if (!free(i)) continue;
          double k = std::min(kseg, ss.k[j]);
          if (in.def->law == ContactLaw::soft)
            k = std::max(
                k, in.soft_k_per_mass * (mmin < 1e300 ? std::min(s.mass[i], mmin) : s.mass[i]));
          k = contact::max_stiffness(in.law, k, ss.area[j]);
          if (!(k > 0)) continue;
          const double inv_m = 1.0 / s.mass[i] + (mmin < 1e300 ? 1.0 / mmin : 0.0);
          const double omega = std::sqrt(k * inv_m);
          const double meff = 1.0 / inv_m;
          double c = 0;
          if (in.def->law == ContactLaw::gap_stress)
            c += in.def->rate_damping * ss.area[j] / in.law.thickness;
          double xi = c / (2.0 * std::sqrt(k * meff)) + in.def->viscous_damping;
          const double dt = 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi) / std::sqrt(2.0);
          if (dt < dt_.dt) dt_ = {dt, "interface", in.def->id, -1};
        }
      }
    }
  }

  std::vector<Interface> ifaces_;
  std::vector<int32_t> nodes_;    // every node of any interface, sorted
  std::vector<int32_t> compact_;  // node -> index in nodes_, -1 if none
  struct Task {
    size_t iface, pass, begin, end;  // slave nodes [begin, end) of a pass
  };
  std::vector<Task> tasks_;  // the evaluation loop's work items, interface by interface
  size_t slaves_ = 0;        // slave nodes of all passes
  std::vector<double> fc_, fold_, xold_;
  double energy_ = 0, energy_booked_ = 0;
  StepLimit dt_;
  bool timestep_ready_ = false;
};

}  // namespace

std::unique_ptr<Component> make_contact_component(const Model& model) {
  if (model.contacts.empty()) return nullptr;
  return std::make_unique<ContactComponent>(model);
}

void finalize_contacts(Model& model) {
  std::set<int64_t> ids;
  for (const auto& d : model.contacts) {
    auto fail = [&](const std::string& what) {
      throw InputError(d.where, fmt::format("contact {}{}: {}", d.id,
                                            d.title.empty() ? "" : " (" + d.title + ")", what));
    };
    if (d.id != 0 && !ids.insert(d.id).second) fail("the id is used by another contact");
    for (const ContactSide* side : {&d.slave, &d.master}) {
      const char* which = side == &d.slave ? "slave" : "master";
      for (int64_t p : side->parts)
        if (model.part_index(p) < 0) fail(fmt::format("{} part {} is not defined", which, p));
      for (int si : side->segment_sets)
        if (si < 0 || si >= static_cast<int>(model.segment_sets.size()))
          fail(fmt::format("{} segment set is not defined", which));
      for (int32_t n : side->nodes)
        if (n < 0 || n >= static_cast<int32_t>(model.nodes.size()))
          fail(fmt::format("{} node index out of range", which));
      if (!(side->stiffness_scale > 0))
        fail(fmt::format("the {} stiffness scale factor must be > 0", which));
    }
    const bool slave_surface = !d.slave.parts.empty() || !d.slave.segment_sets.empty();
    const bool master_surface = !d.master.parts.empty() || !d.master.segment_sets.empty();
    if (!master_surface)
      fail("the master side needs segments (parts or a segment set), not only nodes");
    if (!slave_surface && d.slave.nodes.empty()) fail("the slave side is empty");
    if (d.two_way && !slave_surface)
      fail("a two-way (surface-to-surface) contact needs segments on the slave side too");
    if (d.law == ContactLaw::force_curve || d.law == ContactLaw::gap_stress) {
      if (d.curve < 0 || d.curve >= static_cast<int>(model.curves.size()))
        fail(d.law == ContactLaw::force_curve
                 ? "the force vs penetration law needs a curve"
                 : "the gap-stress law needs a stress vs relative penetration curve");
    }
    if (d.law == ContactLaw::gap_stress) {
      if (d.gap < 0) fail("the gap must be >= 0");
      if (!((d.reference_thickness > 0 ? d.reference_thickness : d.gap) > 0))
        fail(
            "the gap-stress law needs a thickness > 0 for the relative penetration (gap or "
            "reference_thickness)");
      if (!slave_surface)
        fail(
            "the gap-stress law needs slave segments: the force is a stress times the slave node's "
            "area");
    }
    if (!(d.penalty_scale > 0)) fail("the penalty scale factor must be > 0");
    if (!(d.soft_scale > 0)) fail("the soft-constraint scale factor (SOFSCL) must be > 0");
    if (d.cap_factor < 0) fail("the penetration cap factor must be >= 0");
    if (d.rate_damping < 0) fail("the rate damping must be >= 0");
    if (d.viscous_damping < 0 || d.viscous_damping > 1)
      fail("the viscous damping must lie in [0, 1] of critical");
    if (d.static_friction < 0 || d.dynamic_friction < 0) fail("friction coefficients must be >= 0");
    if (d.friction_decay < 0) fail("the friction decay coefficient must be >= 0");
    if (!(d.max_depth_fraction > 0)) fail("the depth limit fraction must be > 0");
  }
}

}  // namespace legsim
