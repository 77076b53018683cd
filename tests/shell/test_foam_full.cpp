// The fully integrated foam hexahedron (fe/foam_full.cpp, LS-DYNA solid ELFORM 2).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../engine/model_builder.hpp"
#include "core/error.hpp"
#include "engine/solver.hpp"
#include "fe/foam.hpp"

using namespace legsim;

namespace {

// An elastic foam of modulus E (loading = unloading, so no hysteresis): at small strain the
// principal-stretch law with Poisson's ratio zero is linear elasticity with G = E / 2.
Model elastic_foam_cube(double h, double E, int elform) {
  Model m = test::box_model({h, h, h}, 1, 1, 1, E, 0.0, 1000);
  Material& mat = m.materials[0];
  mat.kind = MaterialKind::hysteretic_foam;
  mat.foam_loading_modulus = E;
  mat.foam_unloading_modulus = E;
  mat.hysteresis_slope = E;  // the least allowed: the stable step then follows E itself
  m.sections[0].element_formulation = elform;
  m.parts[0].hourglass = HourglassControl{HourglassForm::stiffness, 0.0};  // none
  m.controls.bulk_viscosity_q1 = m.controls.bulk_viscosity_q2 = 0;
  return m;
}

// Drives the cube's nodes slowly (a smooth ramp over T) into the displacement field u_x = a xi eta
// (xi, eta the natural coordinates: the x-y bending hourglass mode) and returns the element's
// internal energy at the end.
double bending_mode_energy(int elform, double h, double E, double a) {
  Model m = elastic_foam_cube(h, E, elform);
  const double T = 0.02;
  std::vector<double> ts, ramp;
  for (int i = 0; i <= 200; ++i) {
    const double t = T * i / 200.0;
    ts.push_back(t);
    ramp.push_back(0.5 * (1 - std::cos(M_PI * t / T)));
  }
  const int c = test::add_curve(m, ts, ramp);
  NodalConstraint yz;
  yz.nodes = test::nodes_where(m, [](double, double, double) { return true; });
  yz.dofs = dof_y | dof_z;
  m.constraints.push_back(yz);
  for (int32_t n : yz.nodes) {
    const double xi = 2 * m.nodes.x[n] / h - 1, eta = 2 * m.nodes.y[n] / h - 1;
    PrescribedMotion pm;
    pm.nodes = {n};
    pm.component = 0;
    pm.kind = MotionKind::displacement;
    pm.curve = c;
    pm.scale = a * xi * eta;
    m.prescribed.push_back(pm);
  }
  m.controls.end_time = T;
  m.finalize();
  Solver s(m);
  while (s.state().time < T - 1e-12) {
    if (s.state().time + s.state().dt > T) s.state().dt = T - s.state().time;
    s.cycle();
  }
  return s.state().energy.internal;
}

}  // namespace

// The x-y bending mode u_x = a xi eta strains a fully integrated element: eps_xx = (2a/h) eta and
// gamma_xy = (2a/h) xi, whose energy 1/2 E eps_xx^2 + 1/2 G gamma_xy^2 with G = E/2 integrates
// (2x2x2 Gauss, exact for these quadratics) to E a^2 h. The one-point element sees no strain at
// its centre in that mode (Flanagan & Belytschko 1981): without hourglass control it stores
// nothing.
TEST(FoamFullSolid, BendingModeStoresItsStrainEnergy) {
  const double h = 0.01, E = 0.9e6, a = 2e-5;
  const double exact = E * a * a * h;
  EXPECT_NEAR(bending_mode_energy(2, h, E, a), exact, 0.01 * exact);
  EXPECT_LT(std::abs(bending_mode_energy(1, h, E, a)), 1e-6 * exact);
}

// A free, distorted element set vibrating in all its modes at once (every node with its own
// velocity) at the solver's own stable step: the step estimate holds for the fully integrated
// element and its work closes the energy balance (central differences conserve energy to second
// order in the step). The test is sharp: with the element's step estimate 1.3 times larger the
// run diverges.
TEST(FoamFullSolid, FreeVibrationIsStableAndConservesEnergy) {
  const double h = 0.01;
  Model m = elastic_foam_cube(h, 0.9e6, 2);
  m.nodes.x[6] += 0.2 * h;  // a distorted shape, not a cube
  m.nodes.y[6] -= 0.1 * h;
  m.nodes.z[1] += 0.15 * h;
  const double v[8][3] = {{0.3, -0.1, 0.2},  {-0.2, 0.4, -0.1}, {0.1, 0.2, -0.3},
                          {-0.4, -0.2, 0.1}, {0.2, 0.1, 0.4},   {-0.1, -0.3, -0.2},
                          {0.3, 0.2, 0.1},   {-0.2, 0.3, -0.4}};
  for (int k = 0; k < 8; ++k) {
    InitialVelocity iv;
    iv.nodes = {m.hexes.nodes[0][k]};
    iv.velocity = {v[k][0], v[k][1], v[k][2]};
    m.initial_velocities.push_back(iv);
  }
  m.finalize();
  Solver s(m);
  const double e0 = s.state().energy.total();
  double ie_max = 0;
  for (int n = 0; n < 5000; ++n) {
    s.cycle();
    ie_max = std::max(ie_max, s.state().energy.internal);
  }
  EXPECT_GT(ie_max, 0.1 * e0) << "the element must store strain energy";
  EXPECT_NEAR(s.state().energy.total(), e0, 0.01 * e0);
  EXPECT_EQ(s.state().energy.hourglass, 0.0);
}

// The solid formulations on offer are 1 and 2, and 2 for foams only: anything else is an input
// error naming the section and where it was defined, not a silent one-point element.
TEST(FoamFullSolid, OtherFormulationsAreInputErrors) {
  const auto message = [](MaterialKind kind, int elform) -> std::string {
    Model m = test::box_model({0.01, 0.01, 0.01}, 1, 1, 1, 1e9, 0.3, 1000, kind);
    m.sections[0].element_formulation = elform;
    m.sections[0].where = SourceLocation{"deck.k", 12, 1};
    try {
      m.finalize();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string elastic = message(MaterialKind::elastic, 2);
  EXPECT_NE(elastic.find("deck.k"), std::string::npos) << elastic;
  EXPECT_NE(elastic.find("12"), std::string::npos) << elastic;
  EXPECT_NE(elastic.find("foam materials only"), std::string::npos) << elastic;
  const std::string other = message(MaterialKind::elastic, 3);
  EXPECT_NE(other.find("formulation 3 is not available"), std::string::npos) << other;
  EXPECT_EQ(message(MaterialKind::elastic, 1), "");
}
