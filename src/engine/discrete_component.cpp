#include "engine/discrete_component.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "discrete/laws.hpp"
#include "discrete/muscle.hpp"
#include "engine/solver.hpp"

namespace legsim {

namespace {

using discrete::hysteresis_step;

// An end as the component sees it: one node (a body's reference node resolved), or a range of
// the patch arrays.
struct EndRef {
  int32_t node = -1;
  uint32_t begin = 0, end = 0;  // patch: [begin, end) of patch_nodes_ / patch_w_
};

struct ElemState {
  EndRef a, b;
  double l0 = 0;                     // initial length
  double l_ref = 0;                  // free length (springs) or slack length (ligaments)
  double d = 0;                      // deflection (or strain) at the last force evaluation
  double f_el = 0;                   // force of the hysteresis law at d
  std::array<double, 3> bd{}, bf{};  // bushings: local deflections and law forces
  double tension = 0;                // total axial force, tension positive (channel)
  double length = 0;
  double rate = 0;  // elongation rate, m/s
  bool failed = false;
  double fail_time = -1;
  double act = 0, lce = 0;  // muscle activation and contractile length
  MuscleDef muscle;
  Vec3 xa_prev, xb_prev;  // end positions at the last force evaluation
  Vec3 fe_prev, fd_prev;  // elastic and damping force on end b at the last evaluation
  bool primed = false;
};

Vec3 pos(const State& s, int32_t i) {
  return {s.x[i], s.y[i], s.z[i]};
}
Vec3 vel(const State& s, int32_t i) {
  return {s.vx[i], s.vy[i], s.vz[i]};
}

class DiscreteComponent : public Component {
 public:
  std::string name() const override { return "discrete"; }

  // Elastic energy of the loading law from zero to the initial deflection d0: a trapezoidal
  // integral over 64 intervals.
  static double initial_energy(const Model& m, const DiscreteElementDef& e, double d0, double l_ref,
                               bool tension_only) {
    if (d0 == 0 || (tension_only && d0 < 0)) return 0.0;
    auto force = [&](double x) {
      const double f = e.strain_abscissa ? discrete::loading_force(e.law, m.curves, x / l_ref)
                                         : discrete::loading_force(e.law, m.curves, x);
      return tension_only ? std::max(f, 0.0) : f;
    };
    const int n = 64;
    double w = 0;
    for (int i = 0; i < n; ++i) {
      const double x0 = d0 * i / n, x1 = d0 * (i + 1) / n;
      w += 0.5 * (force(x0) + force(x1)) * (x1 - x0);
    }
    return w;
  }

  void initialize(const Model& m, State& s) override {
    for (const auto& pm : m.discrete.masses) {
      s.mass[pm.node] += pm.mass;
      s.mass0[pm.node] += pm.mass;
    }
    const auto& defs = m.discrete.elements;
    st_.assign(defs.size(), ElemState{});
    for (size_t k = 0; k < defs.size(); ++k) {
      const DiscreteElementDef& e = defs[k];
      ElemState& es = st_[k];
      es.a = resolve(e, e.a, s);
      es.b = resolve(e, e.b, s);
      es.l0 = norm(end_pos(es.b, s) - end_pos(es.a, s));
      es.length = es.l0;
      if (!(es.l0 > 0) && e.kind != DiscreteKind::bushing)
        throw InputError(e.where,
                         fmt::format("{} element {}: its ends coincide (zero length); the force "
                                     "direction is undefined",
                                     to_string(e.kind), e.id));
      switch (e.kind) {
        case DiscreteKind::spring:
          es.l_ref = e.free_length >= 0 ? e.free_length : es.l0;
          // A spring given a free length other than its length starts loaded: its elastic energy
          // is initial internal energy, or the energy balance would miss it.
          s.internal_pending += initial_energy(m, e, es.l0 - es.l_ref, es.l_ref, false);
          break;
        case DiscreteKind::ligament:
          es.l_ref = slack_length(m, e, es.l0);
          // A pretensioned ligament starts with elastic energy: likewise.
          s.internal_pending += initial_energy(m, e, es.l0 - es.l_ref, es.l_ref, true);
          break;
        case DiscreteKind::muscle:
          init_muscle(m, e, es);
          break;
        default:
          break;
      }
    }
    node_k_.assign(s.nodes(), 0.0);
    node_c_.assign(s.nodes(), 0.0);
  }

  void forces(const Model& m, State& s) override {
    const auto& defs = m.discrete.elements;
    double w_int = 0, w_damp = 0, w_ext = 0;
    for (size_t k = 0; k < defs.size(); ++k) {
      const DiscreteElementDef& e = defs[k];
      ElemState& es = st_[k];
      const Vec3 xa = end_pos(es.a, s), xb = end_pos(es.b, s);
      const Vec3 dx = xb - xa;
      const double len = norm(dx);
      const Vec3 u = len > 0 ? dx / len : Vec3{1, 0, 0};
      // Relative velocity at t(n - 1/2): the damper lags half a step, as is usual in explicit
      // codes.
      const Vec3 dv = end_vel(es.b, s) - end_vel(es.a, s);
      const double rate = dot(dv, u);
      const double dt = es.primed ? s.dt_prev : 0.0;
      Vec3 fe, fd;  // elastic and damping force on end b (end a gets the opposite)
      switch (e.kind) {
        case DiscreteKind::spring: {
          const double d = len - es.l_ref;
          es.f_el = es.primed ? hysteresis_step(e.law, m.curves, es.f_el, es.d, d)
                              : discrete::loading_force(e.law, m.curves, d);
          es.d = d;
          const double fdmp = damper(m, e, rate);
          es.tension = es.f_el + fdmp;
          fe = -es.f_el * u;
          fd = -fdmp * u;
          break;
        }
        case DiscreteKind::ligament: {
          ligament(m, e, es, len);
          double fdmp = es.failed || es.f_el <= 0 ? 0.0 : damper(m, e, rate);
          // Tension only: the damper may relax the element to zero but never push.
          fdmp = std::max(fdmp, -es.f_el);
          // The failure force bounds what the element transmits, its damper included.
          const double strain = (len - es.l_ref) / es.l_ref;
          if (!es.failed && ((e.failure_force > 0 && es.f_el + fdmp >= e.failure_force) ||
                             (e.failure_strain > 0 && strain >= e.failure_strain))) {
            es.failed = true;
            es.fail_time = s.time;
            es.f_el = fdmp = 0;
          }
          es.tension = es.f_el + fdmp;
          fe = -es.f_el * u;
          fd = -fdmp * u;
          break;
        }
        case DiscreteKind::muscle: {
          const double fibre = muscle(m, e, es, len, rate, dt, s.time);
          es.tension = fibre;
          fe = -fibre * u;
          break;
        }
        case DiscreteKind::external_force: {
          es.tension = e.scale * m.curves[e.force_curve].eval(s.time);
          fe = -es.tension * u;
          break;
        }
        case DiscreteKind::bushing: {
          // Relative displacement of b from a since the start, in the bushing frame.
          const Mat3& r = e.frame;
          const Vec3 dl = r * (dx - (end_pos0(m, es.b) - end_pos0(m, es.a)));
          const Vec3 vl = r * dv;
          Vec3 fl, fdl;
          for (int c = 0; c < 3; ++c) {
            es.bf[c] = es.primed ? hysteresis_step(e.axes[c], m.curves, es.bf[c], es.bd[c], dl[c])
                                 : discrete::loading_force(e.axes[c], m.curves, dl[c]);
            es.bd[c] = dl[c];
            fl[c] = es.bf[c];
            fdl[c] = e.axis_damping[c] * vl[c];
          }
          // Local forces resist the relative displacement: on b, minus the law force.
          fe = -transpose_times(r, fl);
          fd = -transpose_times(r, fdl);
          es.tension = norm(fl + fdl);
          break;
        }
      }
      es.length = len;
      es.rate = rate;
      if (es.primed) {
        const Vec3 step = (xb - es.xb_prev) - (xa - es.xa_prev);
        // Work of the nodes on the element (internal, damping) or of the load on the nodes.
        const double we = -0.5 * dot(es.fe_prev + fe, step);
        const double wd = -0.5 * dot(es.fd_prev + fd, step);
        if (e.kind == DiscreteKind::external_force)
          w_ext -= we;
        else
          w_int += we;
        w_damp += wd;
      }
      es.xa_prev = xa;
      es.xb_prev = xb;
      es.fe_prev = fe;
      es.fd_prev = fd;
      es.primed = true;
      const Vec3 f = fe + fd;
      add_force(es.b, f, s);
      add_force(es.a, -1.0 * f, s);
    }
    s.internal_pending += w_int;
    damping_pending_ += w_damp;
    external_pending_ += w_ext;
  }

  void constrain_velocities(const Model&, State& s, double) override {
    // Publish the dampers' and loads' work with the energies of t(n), as the solver does its own.
    s.energy.damping += damping_pending_;
    s.energy.external_work += external_pending_;
    damping_pending_ = external_pending_ = 0;
  }

  StepLimit stable_timestep(const Model& m, const State& s) const override {
    // Gershgorin bound on the highest frequency of the mass-normalised stiffness of the discrete
    // elements: omega^2 <= max over nodes i of sum_e k_e (1/m_i + 1/sqrt(m_i m_j)), and likewise a
    // damping rate; then the critical step of central differences with damping,
    // dt = 2/omega (sqrt(1 + xi^2) - xi) (Belytschko, Liu & Moran 2000, eq. 6.3.14). A node held
    // fixed, or without mass of its own (a body's reference node), does not limit the step.
    const auto& defs = m.discrete.elements;
    if (defs.empty()) return {};
    std::vector<double>& kk = node_k_;
    std::vector<double>& cc = node_c_;
    auto mass_of = [&](int32_t i) {
      return (s.fixed[i] & (dof_x | dof_y | dof_z)) ? 0.0 : s.mass[i];
    };
    for (const auto& es : st_)
      for (const EndRef* r : {&es.a, &es.b})
        for_each_node(*r, [&](int32_t i, double) { kk[i] = cc[i] = 0; });
    // An element of stiffness k between end points that are weighted means (weights w, one for a
    // single node) couples its nodes by k w_i w_j; row i of M^-1/2 K M^-1/2 sums to
    // k w_i sum_j w_j / sqrt(m_i m_j). For two single nodes: k (1/m_a + 1/sqrt(m_a m_b)).
    for (size_t k = 0; k < defs.size(); ++k) {
      const ElemState& es = st_[k];
      if (es.failed) continue;
      double kel = 0, cel = 0;
      stiffness(m, defs[k], es, kel, cel);
      for (const EndRef* ri : {&es.a, &es.b})
        for_each_node(*ri, [&](int32_t i, double wi) {
          const double mi = mass_of(i);
          if (!(mi > 0)) return;
          double g = 0;
          for (const EndRef* rj : {&es.a, &es.b})
            for_each_node(*rj, [&](int32_t j, double wj) {
              const double mj = mass_of(j);
              if (mj > 0) g += wj / std::sqrt(mi * mj);
            });
          kk[i] += kel * wi * g;
          cc[i] += cel * wi * g;
        });
    }
    StepLimit lim;
    for (const auto& es : st_)
      for (const EndRef* r : {&es.a, &es.b})
        for_each_node(*r, [&](int32_t i, double) {
          if (!(kk[i] > 0) && !(cc[i] > 0)) return;
          const double w = std::sqrt(kk[i]);
          const double xi_w = 0.5 * cc[i];  // xi * omega
          // 2/w (sqrt(1 + xi^2) - xi) = 2 / (xi w + sqrt(w^2 + (xi w)^2)), finite for w -> 0.
          const double dt = 2.0 / (xi_w + std::sqrt(w * w + xi_w * xi_w));
          if (dt < lim.dt) lim = {dt, "node", m.nodes.id[i], -1};
        });
    return lim;
  }

  void add_channels(const Model& m, std::vector<Channel>& out) override {
    const auto& defs = m.discrete.elements;
    for (size_t k = 0; k < defs.size(); ++k) {
      const std::string n = defs[k].channel_name();
      out.push_back({n + "_force", "N", "axial force, tension positive",
                     [this, k](const Model&, const State&) { return st_[k].tension; }});
      out.push_back({n + "_length", "m", "distance between the ends",
                     [this, k](const Model&, const State&) { return st_[k].length; }});
      if (defs[k].kind == DiscreteKind::muscle)
        out.push_back({n + "_activation", "1", "contractile activation in [0, 1]",
                       [this, k](const Model&, const State&) { return st_[k].act; }});
      if (defs[k].kind == DiscreteKind::bushing) {
        const char* ax[3] = {"x", "y", "z"};
        for (int c = 0; c < 3; ++c)
          out.push_back(
              {fmt::format("{}_F{}", n, ax[c]), "N",
               "force of the law resisting the relative displacement of end b from end a, "
               "bushing frame",
               [this, k, c](const Model&, const State&) { return st_[k].bf[c]; }});
      }
    }
  }

  void summarize(const Model& m, const State&,
                 std::vector<std::pair<std::string, double>>& out) const override {
    int failed = 0;
    for (size_t k = 0; k < st_.size(); ++k)
      if (st_[k].failed) {
        ++failed;
        out.emplace_back("discrete." + m.discrete.elements[k].channel_name() + ".failure_time",
                         st_[k].fail_time);
      }
    out.emplace_back("discrete.elements", static_cast<double>(st_.size()));
    out.emplace_back("discrete.failed", failed);
  }

 private:
  static Vec3 pos0(const Model& m, int32_t i) { return {m.nodes.x[i], m.nodes.y[i], m.nodes.z[i]}; }

  // f(node, weight) for the nodes of an end (weight 1 for a single node).
  template <class F>
  void for_each_node(const EndRef& r, F&& f) const {
    if (r.node >= 0) {
      f(r.node, 1.0);
      return;
    }
    for (uint32_t q = r.begin; q < r.end; ++q) f(patch_nodes_[q], patch_w_[q]);
  }
  template <class Get>
  Vec3 end_mean(const EndRef& r, Get&& get) const {
    if (r.node >= 0) return get(r.node);
    Vec3 x{};
    for (uint32_t q = r.begin; q < r.end; ++q) x += patch_w_[q] * get(patch_nodes_[q]);
    return x;
  }
  Vec3 end_pos(const EndRef& r, const State& s) const {
    return end_mean(r, [&](int32_t i) { return pos(s, i); });
  }
  Vec3 end_vel(const EndRef& r, const State& s) const {
    return end_mean(r, [&](int32_t i) { return vel(s, i); });
  }
  Vec3 end_pos0(const Model& m, const EndRef& r) const {
    return end_mean(r, [&](int32_t i) { return pos0(m, i); });
  }
  void add_force(const EndRef& r, const Vec3& f, State& s) const {
    for_each_node(r, [&](int32_t i, double w) {
      s.cx[i] += w * f.x;
      s.cy[i] += w * f.y;
      s.cz[i] += w * f.z;
    });
  }

  EndRef resolve(const DiscreteElementDef& e, const DiscreteEnd& end, const State& s) {
    EndRef r;
    if (end.is_patch()) {
      r.begin = static_cast<uint32_t>(patch_nodes_.size());
      patch_nodes_.insert(patch_nodes_.end(), end.patch.begin(), end.patch.end());
      patch_w_.insert(patch_w_.end(), end.weights.begin(), end.weights.end());
      r.end = static_cast<uint32_t>(patch_nodes_.size());
      return r;
    }
    if (end.node >= 0) {
      r.node = end.node;
      return r;
    }
    for (const auto& b : s.bodies)
      if (b.id == end.body) {
        if (b.node < 0)
          throw InputError(
              e.where,
              fmt::format("{} element {}: rigid body {} has no reference node to attach to",
                          to_string(e.kind), e.id, end.body));
        r.node = b.node;
        return r;
      }
    throw InputError(e.where, fmt::format("{} element {}: rigid body {} is not defined",
                                          to_string(e.kind), e.id, end.body));
  }

  static double slack_length(const Model& m, const DiscreteElementDef& e, double l0) {
    switch (e.pretension) {
      case Pretension::none:
        return e.free_length >= 0 ? e.free_length : l0;
      case Pretension::strain:
        return l0 / (1.0 + e.pretension_value);
      case Pretension::force: {
        const double d = discrete::deflection_at_force(e.law, m.curves, e.pretension_value);
        if (!std::isfinite(d))
          throw InputError(
              e.where, fmt::format("ligament element {}: the loading function never reaches the "
                                   "pretension force {} N",
                                   e.id, e.pretension_value));
        // A strain abscissa: d is the strain of the slack length, l0 = ls (1 + d).
        return e.strain_abscissa ? l0 / (1.0 + d) : l0 - d;
      }
    }
    return l0;
  }

  double damper(const Model& m, const DiscreteElementDef& e, double rate) const {
    return e.damping_curve >= 0 ? m.curves[e.damping_curve].eval_extrapolated(rate)
                                : e.damping * rate;
  }

  void ligament(const Model& m, const DiscreteElementDef& e, ElemState& es, double len) {
    if (es.failed) {
      es.f_el = 0;
      return;
    }
    const double elong = len - es.l_ref;
    const double d = e.strain_abscissa ? elong / es.l_ref : elong;
    double f;
    if (d <= 0)
      f = 0;  // slack
    else if (!es.primed || !e.law.hysteresis())
      f = discrete::loading_force(e.law, m.curves, d);
    else
      f = hysteresis_step(e.law, m.curves, es.f_el, std::max(es.d, 0.0), d);
    es.f_el = std::max(0.0, f);
    es.d = d;
  }

  void init_muscle(const Model& m, const DiscreteElementDef& e, ElemState& es) {
    MuscleDef md = e.muscle;
    const bool tendon = md.tendon_stiffness > 0;
    if (md.optimal_length <= 0) md.optimal_length = tendon ? 0.5 * es.l0 : es.l0;
    md = discrete::with_defaults(md);
    es.lce = tendon ? (md.initial_ce_length > 0 ? md.initial_ce_length : md.optimal_length) : es.l0;
    if (tendon && md.tendon_slack <= 0) md.tendon_slack = es.l0 - es.lce;
    if (md.rest_length <= 0) md.rest_length = es.lce;
    if (tendon && !(md.tendon_slack > 0 && es.lce < es.l0))
      throw InputError(
          e.where, fmt::format("muscle element {}: the contractile length ({} m) must be shorter "
                               "than the muscle ({} m) to leave room for the tendon",
                               e.id, es.lce, es.l0));
    es.muscle = md;
    es.act = md.activation_curve >= 0
                 ? std::clamp(m.curves[md.activation_curve].eval(0.0), 0.0, 1.0)
                 : 0.0;
  }

  double muscle(const Model& m, const DiscreteElementDef&, ElemState& es, double len, double rate,
                double dt, double t) {
    const MuscleDef& md = es.muscle;
    if (dt > 0 && md.activation_curve >= 0) {
      const double u = std::clamp(m.curves[md.activation_curve].eval(t), 0.0, 1.0);
      es.act = discrete::activation_step(md, es.act, u, dt);
    }
    if (md.tendon_stiffness > 0) {
      es.lce = discrete::tendon_equilibrium(md, m.curves, es.act, len, es.lce, dt);
      return discrete::tendon_force(md, len - es.lce);
    }
    es.lce = len;
    return std::max(0.0, discrete::fibre_force(md, m.curves, es.act, len, rate));
  }

  void stiffness(const Model& m, const DiscreteElementDef& e, const ElemState& es, double& k,
                 double& c) const {
    switch (e.kind) {
      case DiscreteKind::spring:
      case DiscreteKind::ligament:
        k = discrete::max_stiffness(e.law, m.curves);
        if (e.kind == DiscreteKind::ligament && e.strain_abscissa) k /= es.l_ref;
        c = e.damping_curve >= 0 ? m.curves[e.damping_curve].max_slope() : e.damping;
        break;
      case DiscreteKind::muscle: {
        const MuscleDef& md = es.muscle;
        const double fibre_k = discrete::passive_stiffness(md, m.curves, es.lce) +
                               2.0 * md.max_force / (md.fl_width * md.optimal_length);
        const double fibre_c = md.max_force * discrete::force_velocity_slope0(md) + md.damping;
        if (md.tendon_stiffness > 0) {
          // In series the tendon bounds the stiffness, and the fibre's damping sits behind it.
          k = md.tendon_stiffness;
          c = 0;
        } else {
          k = fibre_k;
          c = fibre_c;
        }
        break;
      }
      case DiscreteKind::external_force:
        k = c = 0;
        break;
      case DiscreteKind::bushing:
        k = c = 0;
        for (int a = 0; a < 3; ++a) {
          k = std::max(k, discrete::max_stiffness(e.axes[a], m.curves));
          c = std::max(c, e.axis_damping[a]);
        }
        break;
    }
  }

  std::vector<ElemState> st_;
  std::vector<int32_t> patch_nodes_;  // the patch ends' nodes, end after end
  std::vector<double> patch_w_;       // and their weights
  mutable std::vector<double> node_k_, node_c_;
  double damping_pending_ = 0, external_pending_ = 0;
};

}  // namespace

std::unique_ptr<Component> make_discrete_component(const Model& model) {
  if (model.discrete.empty()) return nullptr;
  return std::make_unique<DiscreteComponent>();
}

}  // namespace legsim
