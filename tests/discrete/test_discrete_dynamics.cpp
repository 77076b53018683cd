// Discrete elements in the explicit cycle, against analytic single-degree-of-freedom solutions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../engine/model_builder.hpp"
#include "discrete/muscle.hpp"
#include "engine/component.hpp"
#include "engine/solver.hpp"

using namespace legsim;
using legsim::test::add_curve;

namespace {

// Nodes on the x axis at the given positions, ids from 1; node index 0 fixed, the others free.
Model line_model(std::vector<double> xs, double end_time) {
  Model m;
  for (size_t i = 0; i < xs.size(); ++i) m.nodes.add(static_cast<int64_t>(i) + 1, xs[i], 0, 0);
  NodalConstraint fix;
  fix.nodes = {0};
  fix.dofs = dof_x | dof_y | dof_z;
  m.constraints.push_back(fix);
  m.controls.end_time = end_time;
  m.index_nodes();
  return m;
}

DiscreteElementDef element(DiscreteKind kind, int32_t a, int32_t b, int64_t id = 1) {
  DiscreteElementDef e;
  e.id = id;
  e.kind = kind;
  e.a.node = a;
  e.b.node = b;
  return e;
}

void add_mass(Model& m, int32_t node, double mass) {
  PointMass pm;
  pm.node = node;
  pm.mass = mass;
  m.discrete.masses.push_back(pm);
}

double channel(const Model& m, const Solver& s, const std::string& name) {
  for (const auto& c : s.channels())
    if (c.name == name) return c.value(m, s.state());
  ADD_FAILURE() << "no channel " << name;
  return 0;
}

}  // namespace

// Undamped spring-mass (any dynamics text, e.g. Meirovitch 1986 ch. 1): period 2 pi sqrt(m/k). The
// step is kept small (omega dt = 0.02) so that the central-difference period error
// ((omega dt)^2 / 24) is negligible; kinetic + strain energy is conserved.
TEST(DiscreteDynamics, SpringMassOscillatesAtSqrtKOverM) {
  const double k = 2.0e4, mass = 0.5, w = std::sqrt(k / mass), period = 2 * M_PI / w;
  Model m = line_model({0.0, 0.1}, 5 * period);
  add_mass(m, 1, mass);
  DiscreteElementDef e = element(DiscreteKind::spring, 0, 1);
  e.law.stiffness = k;
  m.discrete.elements.push_back(e);
  InitialVelocity iv;
  iv.nodes = {1};
  iv.velocity = {1.0, 0, 0};
  m.initial_velocities.push_back(iv);
  m.controls.max_timestep = 0.02 / w;
  m.finalize();
  Solver s(m);
  std::vector<double> ups;
  double x_prev = 0, t_prev = 0;
  double emax = 0, emin = 1e30;
  while (s.state().time < 4.5 * period) {
    s.cycle();
    const double x = s.state().x[1] - 0.1, t = s.state().time;
    if (x_prev < 0 && x >= 0) ups.push_back(t_prev + (0 - x_prev) / (x - x_prev) * (t - t_prev));
    x_prev = x;
    t_prev = t;
    const double e_tot = s.state().energy.kinetic + s.state().energy.internal;
    emax = std::max(emax, e_tot);
    emin = std::min(emin, e_tot);
  }
  ASSERT_GE(ups.size(), 3u);
  const double measured = (ups.back() - ups.front()) / (ups.size() - 1);
  EXPECT_NEAR(measured, period, 1e-4 * period);
  EXPECT_NEAR(emax, 0.25, 1e-6);  // m v^2 / 2
  EXPECT_NEAR(emin, 0.25, 1e-6);
}

// The critical step of central differences for a grounded spring-mass is 2 / omega = 2 sqrt(m/k)
// (Belytschko, Liu & Moran 2000, sec. 6.3); the solver takes the scale factor 0.9 of it.
TEST(DiscreteDynamics, StableStepOfAGroundedSpringIsTwoSqrtMOverK) {
  const double k = 1e5, mass = 0.2;
  Model m = line_model({0.0, 0.05}, 1.0);
  add_mass(m, 1, mass);
  DiscreteElementDef e = element(DiscreteKind::spring, 0, 1);
  e.law.stiffness = k;
  m.discrete.elements.push_back(e);
  m.finalize();
  Solver s(m);
  s.compute_forces();
  EXPECT_NEAR(s.state().dt, 0.9 * 2 * std::sqrt(mass / k), 1e-15);
  // The run names the spring's free node (user id 2) as what sets the step.
  EXPECT_EQ(step_control_text(s.state()), "node 2");
}

// At that step the oscillation is stable with the amplitude of the discrete solution
// x_n = A sin(W n dt), sin(W dt / 2) = w dt / 2, started from x_0 = 0 with v(1/2) = v0:
// A = v0 dt / sin(W dt) (Belytschko, Liu & Moran 2000, sec. 6.3), constant over 3000 periods.
TEST(DiscreteDynamics, StableAtTheStepItReports) {
  const double k = 1e5, mass = 0.2, w = std::sqrt(k / mass);
  Model m = line_model({0.0, 0.05}, 1.0);
  add_mass(m, 1, mass);
  DiscreteElementDef e = element(DiscreteKind::spring, 0, 1);
  e.law.stiffness = k;
  m.discrete.elements.push_back(e);
  InitialVelocity iv;
  iv.nodes = {1};
  iv.velocity = {1.0, 0, 0};
  m.initial_velocities.push_back(iv);
  m.finalize();
  Solver s(m);
  s.compute_forces();
  const double dt = s.state().dt;
  const double amp = dt / std::sin(2 * std::asin(w * dt / 2));
  double amax = 0;
  for (int i = 0; i < 20000; ++i) {
    s.cycle();
    amax = std::max(amax, std::abs(s.state().x[1] - 0.05));
  }
  EXPECT_NEAR(amax, amp, 0.01 * amp);
}

// A tension-only element (a ligament) pulls when longer than its slack length and never pushes:
// a mass thrown towards the anchor passes the slack length at constant speed (no force), and its
// force is >= 0 throughout (model-spec section 5).
TEST(DiscreteDynamics, TensionOnlyNeverPushes) {
  const double k = 1e4, mass = 1.0;
  Model m = line_model({0.0, 0.1}, 1.0);
  add_mass(m, 1, mass);
  DiscreteElementDef e = element(DiscreteKind::ligament, 0, 1);
  e.law.stiffness = k;
  m.discrete.elements.push_back(e);
  InitialVelocity iv;
  iv.nodes = {1};
  iv.velocity = {-0.5, 0, 0};  // shortening: slack at once
  m.initial_velocities.push_back(iv);
  m.controls.max_timestep = 1e-4;
  m.finalize();
  Solver s(m);
  for (int i = 0; i < 1000; ++i) {  // 0.1 s: the node travels 50 mm towards the anchor
    s.cycle();
    EXPECT_EQ(channel(m, s, "discrete1_force"), 0.0);
    EXPECT_DOUBLE_EQ(s.state().vx[1], -0.5);
  }
  // Thrown the other way: it is pulled back once beyond the slack length, never pushed.
  m.initial_velocities[0].velocity = {2.0, 0, 0};
  Solver s2(m);
  double fmax = 0;
  for (int i = 0; i < 5000; ++i) {
    s2.cycle();
    const double f = channel(m, s2, "discrete1_force");
    EXPECT_GE(f, 0.0);
    const double stretch = std::abs(s2.state().x[1]) - 0.1;  // it may fly past the anchor
    EXPECT_NEAR(f, stretch > 0 ? k * stretch : 0.0, 1e-9);
    fmax = std::max(fmax, f);
  }
  EXPECT_GT(fmax, 0.5 * 2.0 * std::sqrt(k * mass));  // it did load (peak k v / omega = v sqrt(k m))
}

// Pretension as an initial strain (model-spec section 5: slack length = initial length / 1.10)
// and as an initial force: the element starts at that force.
TEST(DiscreteDynamics, LigamentPretensionFromStrainOrForce) {
  Model m = line_model({0.0, 0.11, 0.0, 0.05}, 1.0);
  m.constraints[0].nodes = {0, 1, 2, 3};
  const int c = add_curve(m, {0, 0.002, 0.01}, {0, 10, 410});  // toe region then 50 N/mm
  DiscreteElementDef a = element(DiscreteKind::ligament, 0, 1, 1);
  a.law.stiffness = 2e4;
  a.pretension = Pretension::strain;
  a.pretension_value = 0.10;
  DiscreteElementDef b = element(DiscreteKind::ligament, 2, 3, 2);
  b.law.curve = c;
  b.pretension = Pretension::force;
  b.pretension_value = 60.0;
  m.discrete.elements = {a, b};
  m.finalize();
  Solver s(m);
  s.compute_forces();
  EXPECT_NEAR(channel(m, s, "discrete1_force"), 2e4 * (0.11 - 0.11 / 1.10), 1e-9);
  EXPECT_NEAR(channel(m, s, "discrete2_force"), 60.0, 1e-6);
}

// A spring given a free length shorter than its length starts loaded: its elastic energy
// k (l0 - lf)^2 / 2 is initial internal energy, so released it becomes kinetic energy while the
// internal energy never goes below zero and the balance holds (Meirovitch 1986 ch. 1).
// Fails where the initial energy is not booked: the internal energy then falls to -k (l0 - lf)^2
// / 2.
TEST(DiscreteDynamics, SpringStartingLoadedBooksItsEnergy) {
  const double k = 1e5, mass = 0.2, l0 = 0.05, lf = 0.04;
  Model m = line_model({0.0, l0}, 1.0);
  add_mass(m, 1, mass);
  DiscreteElementDef e = element(DiscreteKind::spring, 0, 1);
  e.law.stiffness = k;
  e.free_length = lf;
  m.discrete.elements.push_back(e);
  // omega dt = 0.02: the discrete energy differs from k x^2 / 2 + m v^2 / 2 by (omega dt)^2 / 4.
  m.controls.max_timestep = 0.02 / std::sqrt(k / mass);
  m.finalize();
  Solver s(m);
  const double w0 = 0.5 * k * (l0 - lf) * (l0 - lf);
  EXPECT_NEAR(s.state().energy.initial_total, w0, 1e-9 * w0);
  double ke_max = 0, ie_min = 1e30;
  for (int i = 0; i < 2000; ++i) {
    s.cycle();
    ke_max = std::max(ke_max, s.state().energy.kinetic);
    ie_min = std::min(ie_min, s.state().energy.internal);
    ASSERT_NEAR(s.state().energy.ratio(), 1.0, 1e-3);
  }
  EXPECT_NEAR(ke_max, w0, 0.01 * w0);
  EXPECT_GT(ie_min, -1e-9 * w0);
}

// A ligament pulled at constant speed v fails when its force reaches the failure force, at
// t = F_fail / (k v), and carries nothing afterwards.
TEST(DiscreteDynamics, LigamentFailsAtItsFailureForce) {
  const double k = 5e4, v = 1.0, f_fail = 300.0;
  Model m = line_model({0.0, 0.1}, 1.0);
  const int c = add_curve(m, {0, 1}, {v, v});
  PrescribedMotion pm;
  pm.nodes = {1};
  pm.component = 0;
  pm.kind = MotionKind::velocity;
  pm.curve = c;
  m.prescribed.push_back(pm);
  DiscreteElementDef e = element(DiscreteKind::ligament, 0, 1);
  e.law.stiffness = k;
  e.failure_force = f_fail;
  m.discrete.elements.push_back(e);
  m.controls.max_timestep = 1e-5;
  m.finalize();
  Solver s(m);
  double fmax = 0, t_drop = -1;
  for (int i = 0; i < 2000; ++i) {
    s.cycle();
    const double f = channel(m, s, "discrete1_force");
    fmax = std::max(fmax, f);
    if (t_drop < 0 && fmax > 0 && f == 0) t_drop = s.state().time;
    if (t_drop >= 0) {
      EXPECT_EQ(f, 0.0);
    }
  }
  EXPECT_LE(fmax, f_fail);
  EXPECT_GE(fmax, f_fail - k * v * 1e-5 * 1.0001);
  EXPECT_NEAR(t_drop, f_fail / (k * v), 1.5e-5);
  std::vector<std::pair<std::string, double>> summary;
  s.components()[0]->summarize(m, s.state(), summary);
  bool found = false;
  for (const auto& [key, val] : summary)
    if (key == "discrete.discrete1.failure_time") found = std::abs(val - t_drop) < 1e-12;
  EXPECT_TRUE(found);
}

// A bushing with hysteresis dissipates: after a loading-unloading cycle driven by a prescribed
// motion, the internal energy (elastic + hysteretic work) left equals the loop area, here the
// triangle between loading k and unloading k_u with an infinite hysteresis slope:
// W = k d^2 / 2 - (k d)^2 / (2 k_u)... for a jump to the unloading line the returned work is
// k_u d^2 / 2, so the dissipated work is (k - k_u) d^2 / 2.
TEST(DiscreteDynamics, BushingHysteresisDissipatesTheLoopArea) {
  const double k = 1553e3, ku = 155.3e3, d = 0.002;  // interosseous membrane (model-spec section 5)
  Model m = line_model({0.0, 0.0}, 1.0);
  m.nodes.y[1] = 0.05;
  const int c = add_curve(m, {0, 0.01, 0.02, 1}, {0, d, 0, 0});
  PrescribedMotion pm;
  pm.nodes = {1};
  pm.component = 0;
  pm.kind = MotionKind::displacement;
  pm.curve = c;
  m.prescribed.push_back(pm);
  NodalConstraint fy;
  fy.nodes = {1};
  fy.dofs = dof_y | dof_z;
  m.constraints.push_back(fy);
  DiscreteElementDef e = element(DiscreteKind::bushing, 0, 1);
  for (auto& ax : e.axes) {
    ax.stiffness = k;
    ax.unload_stiffness = ku;
  }
  m.discrete.elements.push_back(e);
  m.controls.max_timestep = 1e-5;
  m.finalize();
  Solver s(m);
  while (s.state().time < 0.03) s.cycle();
  EXPECT_NEAR(channel(m, s, "discrete1_Fx"), 0.0, 1e-6);
  EXPECT_NEAR(s.state().energy.internal, 0.5 * (k - ku) * d * d, 1e-3 * 0.5 * (k - ku) * d * d);
}

// Hill muscle, isometric (Zajac 1989): fully activated between two fixed nodes the force is
// F_max f_l(L) with f_l = exp(-(L/L_opt - 1)^2 / 0.45) (Thelen 2003), at several lengths.
TEST(DiscreteDynamics, HillMuscleIsometricForceLength) {
  const double lopt = 0.1, fmax = 2000;
  const std::vector<double> ratios = {0.6, 0.8, 1.0, 1.2, 1.5};
  std::vector<double> xs;
  for (double r : ratios) {
    xs.push_back(0.0);
    xs.push_back(r * lopt);
  }
  Model m = line_model(xs, 1.0);
  for (size_t i = 0; i < xs.size(); ++i) m.constraints[0].nodes.push_back(static_cast<int32_t>(i));
  const int act = add_curve(m, {0, 1}, {1, 1});
  for (size_t i = 0; i < ratios.size(); ++i) {
    DiscreteElementDef e = element(DiscreteKind::muscle, static_cast<int32_t>(2 * i),
                                   static_cast<int32_t>(2 * i + 1), static_cast<int64_t>(i) + 1);
    e.muscle.max_force = fmax;
    e.muscle.optimal_length = lopt;
    e.muscle.activation_curve = act;
    m.discrete.elements.push_back(e);
  }
  m.controls.max_timestep = 1e-4;
  m.finalize();
  Solver s(m);
  for (int i = 0; i < 100; ++i) s.cycle();
  for (size_t i = 0; i < ratios.size(); ++i) {
    const double expected = fmax * std::exp(-(ratios[i] - 1) * (ratios[i] - 1) / 0.45);
    EXPECT_NEAR(channel(m, s, "discrete" + std::to_string(i + 1) + "_force"), expected, 1e-9 * fmax)
        << "L/Lopt = " << ratios[i];
  }
}

// Hill 1938: shortening at the maximum speed, a fully active muscle exerts no active force; at
// half the speed, F_max f_l(L) (1 - 1/2) / (1 + 2) (a/F0 = 0.25). Driven by a prescribed velocity.
TEST(DiscreteDynamics, HillMuscleZeroActiveForceAtMaxShorteningSpeed) {
  const double lopt = 0.1, fmax = 1000, vmax = 10 * lopt;
  for (double frac : {1.0, 0.5}) {
    Model m = line_model({0.0, lopt}, 1.0);
    const int act = add_curve(m, {0, 1}, {1, 1});
    const int vel = add_curve(m, {0, 1}, {-frac * vmax, -frac * vmax});
    PrescribedMotion pm;
    pm.nodes = {1};
    pm.component = 0;
    pm.kind = MotionKind::velocity;
    pm.curve = vel;
    m.prescribed.push_back(pm);
    DiscreteElementDef e = element(DiscreteKind::muscle, 0, 1);
    e.muscle.max_force = fmax;
    e.muscle.optimal_length = lopt;
    e.muscle.activation_curve = act;
    m.discrete.elements.push_back(e);
    m.controls.max_timestep = 1e-5;
    m.finalize();
    Solver s(m);
    for (int i = 0; i < 200; ++i) {
      s.cycle();
      const double len = s.state().x[1];
      const double fl = std::exp(-(len / lopt - 1) * (len / lopt - 1) / 0.45);
      const double fv = frac == 1.0 ? 0.0 : 0.5 / 3.0;
      EXPECT_NEAR(channel(m, s, "discrete1_force"), fmax * fl * fv, 1e-9 * fmax)
          << "v/vmax = " << frac;
    }
  }
}

// An external force along the element from a curve (the UVa rig's Achilles tension, model-spec
// section 9): the free node accelerates towards the anchor at F / m, and the load's work is
// booked as external work (= the kinetic energy it gave).
TEST(DiscreteDynamics, ExternalForceAlongTheElement) {
  const double f = 50.0, mass = 2.0;
  Model m = line_model({0.0, 0.3}, 1.0);
  add_mass(m, 1, mass);
  const int c = add_curve(m, {0, 1}, {f, f});
  DiscreteElementDef e = element(DiscreteKind::external_force, 0, 1);
  e.force_curve = c;
  m.discrete.elements.push_back(e);
  m.controls.max_timestep = 1e-4;
  m.finalize();
  Solver s(m);
  for (int i = 0; i < 1000; ++i) s.cycle();
  EXPECT_NEAR(s.state().ax[1], -f / mass, 1e-12);
  EXPECT_NEAR(s.state().energy.external_work, s.state().energy.kinetic,
              1e-6 * s.state().energy.kinetic);
}

// A patch end (an interpolation constraint in translation, like LS-DYNA's
// *CONSTRAINED_INTERPOLATION) is the weighted mean of its nodes: the element's length is measured
// to that mean, and the force on the end goes to the nodes by the weights, so the nodal forces sum
// to the element force and do work only through the mean's motion (the energy balance closes).
TEST(DiscreteDynamics, PatchEndSharesTheForceByItsWeights) {
  Model m = line_model({0.0, 0.1, 0.1, 0.1}, 1.0);
  m.nodes.y[1] = -0.01;
  m.nodes.y[2] = 0.01;
  m.nodes.z[3] = 0.02;
  m.index_nodes();
  for (int32_t i : {1, 2, 3}) add_mass(m, i, 0.1);
  const double k = 2e4, free = 0.05;
  DiscreteElementDef e = element(DiscreteKind::spring, 0, -1);
  e.b.patch = {1, 2, 3};
  e.b.weights = {0.5, 0.3, 0.2};
  e.law.stiffness = k;
  e.free_length = free;
  m.discrete.elements.push_back(e);
  m.controls.end_time = 10.0;
  // A small step (omega dt = 0.02 for the stiffest mode) keeps the central-difference energy
  // error negligible.
  m.controls.max_timestep = 0.02 / std::sqrt(k * 0.5 / 0.1);
  m.finalize();
  Solver s(m);
  s.compute_forces();
  const Vec3 mean{0.1, 0.5 * -0.01 + 0.3 * 0.01, 0.2 * 0.02};
  const double len = norm(mean);
  EXPECT_NEAR(channel(m, s, "discrete1_length"), len, 1e-15);
  const double f = k * (len - free);
  EXPECT_NEAR(channel(m, s, "discrete1_force"), f, 1e-9 * f);
  const State& st = s.state();
  for (int q = 0; q < 3; ++q) {
    const int32_t i = e.b.patch[q];
    const Vec3 fi{st.cx[i], st.cy[i], st.cz[i]};
    const Vec3 want = -e.b.weights[q] * f * (mean / len);  // pulled towards the anchor
    EXPECT_NEAR(norm(fi - want), 0.0, 1e-9 * f) << "patch node " << i;
  }
  // Released, the patch swings and stretches on the spring: kinetic plus stored energy stays the
  // initial stored energy (the work of the nodal forces is the element's).
  const double e0 = 0.5 * k * (len - free) * (len - free);
  double xmax = 0;
  for (int n = 0; n < 20000; ++n) {
    s.cycle();
    xmax = std::max(xmax, std::abs(s.state().x[1] - 0.1));
  }
  EXPECT_NEAR(s.state().energy.kinetic + s.state().energy.internal, e0, 2e-3 * e0);
  EXPECT_GT(xmax, 0.01);  // it did move
}

// Patch weights that do not sum to one, or a node out of range, are input errors naming the
// element.
TEST(DiscreteDynamics, BadPatchEndIsAnError) {
  for (int variant = 0; variant < 2; ++variant) {
    Model m = line_model({0.0, 0.1, 0.1}, 1.0);
    add_mass(m, 1, 0.1);
    add_mass(m, 2, 0.1);
    DiscreteElementDef e = element(DiscreteKind::spring, 0, -1, 7);
    e.b.patch = {1, variant == 0 ? 2 : 9};
    e.b.weights = {0.5, variant == 0 ? 0.4 : 0.5};
    e.law.stiffness = 1e3;
    m.discrete.elements.push_back(e);
    try {
      m.finalize();
      ADD_FAILURE() << "accepted variant " << variant;
    } catch (const InputError& err) {
      const std::string what = err.what();
      EXPECT_NE(what.find("element 7"), std::string::npos) << what;
      EXPECT_NE(what.find(variant == 0 ? "sum to 1" : "not defined"), std::string::npos) << what;
    }
  }
}
