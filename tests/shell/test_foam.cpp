// Soft tissue / foam materials for solids (fe/foam.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../engine/model_builder.hpp"
#include "core/constants.hpp"
#include "engine/solver.hpp"
#include "fe/foam.hpp"

using namespace legsim;

namespace {

// The thesis plantar tissue (MADYMO hysteresis model: loading 0.9 MPa, unloading 0.009 MPa,
// hysteresis slope 90 MPa).
Material plantar() {
  Material m;
  m.id = 1;
  m.kind = MaterialKind::hysteretic_foam;
  m.density = 1000;
  m.youngs = 0.9e6;
  m.poisson = 0;
  m.foam_loading_modulus = 0.9e6;
  m.foam_unloading_modulus = 0.009e6;
  m.hysteresis_slope = 90e6;
  return m;
}

// Energy a loading-unloading loop to eps_m absorbs (the area between the paths): loading along
// kL eps, unloading along the hysteresis slope HS to the unloading line kU eps, met at
// eps* = (HS - kL) eps_m / (HS - kU), then along it to zero.
double loop_energy(double kl, double ku, double hs, double em) {
  const double es = (hs - kl) * em / (hs - ku);
  const double returned = 0.5 * (kl * em + ku * es) * (em - es) + 0.5 * ku * es * es;
  return 0.5 * kl * em * em - returned;
}

}  // namespace

// The one-dimensional MADYMO hysteresis law (TNO MADYMO Theory Manual, hysteresis model 2):
// loading follows the loading function, a reversal drops along the hysteresis slope to the
// unloading function and follows it; the loop encloses the analytic area.
TEST(FoamLaw, LoadingUnloadingLoopFollowsTheCurves) {
  const Material m = plantar();
  FoamLaw law(m, nullptr, nullptr);
  double s_h = 0, e_prev = 0, s = 0, work = 0;
  const int n = 5000;
  const double em = 0.5;
  auto step = [&](double e) {
    double tangent = 0;
    const double s_new = law.update(s_h, e_prev, e, tangent);
    work += 0.5 * (s + s_new) * (e - e_prev);
    s = s_new;
    e_prev = e;
  };
  for (int i = 1; i <= n; ++i) {
    step(em * i / n);
    EXPECT_NEAR(s, 0.9e6 * e_prev, 1e-9 * 0.9e6);
  }
  for (int i = n - 1; i >= 0; --i) {
    step(em * i / n);
    if (e_prev < 0.45) {
      EXPECT_NEAR(s, 0.009e6 * e_prev, 1e-6 * 0.9e6);
    }
  }
  EXPECT_NEAR(work, loop_energy(0.9e6, 0.009e6, 90e6, em),
              1e-3 * loop_energy(0.9e6, 0.009e6, 90e6, em));
}

// The same loop on a solid cube under slow uniaxial compression to 50 % and back: the nominal
// stress at the peak is the loading modulus times the strain, and the energy the element absorbs
// (its internal energy after the loop) is the loop's area times the volume, within 2 %. The same
// for the one-point element and the fully integrated one (fe/foam_full.cpp, ELFORM 2), whose
// eight Gauss points all see the homogeneous strain.
TEST(FoamSolid, CompressionLoopAbsorbsTheHysteresisEnergy) {
  for (int elform : {1, 2}) {
    SCOPED_TRACE(elform);
    const double h = 0.01, em = 0.5, T = 0.04;
    Model m = test::box_model({h, h, h}, 1, 1, 1, 0.9e6, 0.0, 1000);
    m.materials[0] = plantar();
    m.sections[0].element_formulation = elform;
    NodalConstraint bottom;
    bottom.nodes = test::nodes_where(m, [](double, double, double z) { return z < 1e-9; });
    bottom.dofs = dof_z;
    m.constraints.push_back(bottom);
    NodalConstraint corner;
    corner.nodes = {0};
    corner.dofs = dof_x | dof_y;
    m.constraints.push_back(corner);
    std::vector<double> ts, ds;
    for (int i = 0; i <= 400; ++i) {
      const double t = T * i / 400.0;
      ts.push_back(t);
      ds.push_back(-em * h * 0.5 * (1 - std::cos(2 * M_PI * t / T)));  // smooth in and out
    }
    const int c = test::add_curve(m, ts, ds);
    PrescribedMotion pm;
    pm.nodes = test::nodes_where(m, [&](double, double, double z) { return z > h - 1e-9; });
    pm.component = 2;
    pm.kind = MotionKind::displacement;
    pm.curve = c;
    m.prescribed.push_back(pm);
    m.controls.bulk_viscosity_q1 = m.controls.bulk_viscosity_q2 = 0;
    m.controls.end_time = T;
    m.finalize();
    Solver s(m);
    ASSERT_EQ(s.state().hex_blocks[0].full_integration, elform == 2);
    double peak = 0;
    while (s.state().time < T - 1e-12) {
      if (s.state().time + s.state().dt > T) s.state().dt = T - s.state().time;
      s.cycle();
      peak = std::min(peak, s.state().hex_blocks[0].stress[2][0]);
    }
    EXPECT_NEAR(-peak, 0.9e6 * em, 0.02 * 0.9e6 * em);
    const double e_ref = loop_energy(0.9e6, 0.009e6, 90e6, em) * h * h * h;
    EXPECT_NEAR(s.state().energy.internal, e_ref, 0.02 * e_ref);
  }
}

// A pad of low-density foam (LS-DYNA *MAT_057 style: nominal stress vs strain curve) crushed to
// 5 % of its height keeps running: no element inverts, the lock-up stiffening holds the volume,
// and the stress at the end exceeds the curve's plateau.
TEST(FoamSolid, CrushedToFivePercentKeepsRunning) {
  const double h = 0.01, T = 0.01;
  Model m = test::box_model({0.02, 0.02, h}, 2, 2, 2, 1e6, 0.0, 50);
  m.materials[0].kind = MaterialKind::low_density_foam;
  m.materials[0].foam_loading_curve =
      test::add_curve(m, {0, 0.05, 0.7, 0.9}, {0, 0.1e6, 0.15e6, 1e6});
  m.materials[0].foam_unloading_scale = 0.2;
  NodalConstraint bottom;
  bottom.nodes = test::nodes_where(m, [](double, double, double z) { return z < 1e-9; });
  bottom.dofs = dof_x | dof_y | dof_z;
  m.constraints.push_back(bottom);
  const int c = test::add_curve(m, {0, T, 1}, {0, -0.95 * h, -0.95 * h});
  PrescribedMotion pm;
  pm.nodes = test::nodes_where(m, [&](double, double, double z) { return z > h - 1e-9; });
  pm.component = 2;
  pm.kind = MotionKind::displacement;
  pm.curve = c;
  m.prescribed.push_back(pm);
  // Bonded between two platens: the top held laterally too (a free top lets the crushed pad,
  // whose compressive stress far exceeds its shear modulus, buckle sideways, as a real one would).
  NodalConstraint top;
  top.nodes = pm.nodes;
  top.dofs = dof_x | dof_y;
  m.constraints.push_back(top);
  m.controls.end_time = T;
  m.finalize();
  Solver s(m);
  ASSERT_NO_THROW({
    while (s.state().time < T) s.cycle();
  });
  const auto& b = s.state().hex_blocks[0];
  double vmin = 1e30, smin = 0;
  for (size_t e = 0; e < b.size(); ++e) {
    vmin = std::min(vmin, b.volume[e] / b.volume0[e]);
    smin = std::min(smin, b.stress[2][e]);
  }
  EXPECT_GT(vmin, 0.0);
  EXPECT_LT(vmin, 0.1);
  EXPECT_LT(smin, -0.15e6);
}

// The stiffness hourglass control of a foam absorbs energy over a closed cycle, also through
// lock-up: one plantar-tissue element is crushed to 5 % of its height (past the 0.9 compaction
// strain) with its top face driven in the x-y hourglass pattern, then brought back to its
// initial shape. The element's hourglass work over the cycle must be >= 0 (Flanagan and
// Belytschko 1981: the hourglass forces are an elastic restraint, or a damper, never a source).
// A stiffness that jumps with the lock-up and back stores force it does not release: before, the
// cycle ended with -2 mJ of hourglass energy.
TEST(FoamSolid, HourglassControlCreatesNoEnergyThroughLockUp) {
  const double L = 0.01, T = 0.004;
  Model m = test::box_model({L, L, L}, 1, 1, 1, 0.9e6, 0.0, 1000);
  m.materials[0] = plantar();
  m.parts[0].hourglass = HourglassControl{HourglassForm::stiffness, 0.1};
  NodalConstraint bottom;
  bottom.nodes = test::nodes_where(m, [](double, double, double z) { return z < 1e-9; });
  bottom.dofs = dof_x | dof_y | dof_z;
  m.constraints.push_back(bottom);
  const int crush = test::add_curve(m, {0, T / 2, T}, {0, -0.95 * L, 0});
  const int plus = test::add_curve(m, {0, T / 2, T}, {0, 0.05 * L, 0});
  const int minus = test::add_curve(m, {0, T / 2, T}, {0, -0.05 * L, 0});
  auto top = [&](int sx) {
    return test::nodes_where(m, [&](double x, double y, double z) {
      const bool same = (x < 1e-9) == (y < 1e-9);
      return z > L - 1e-9 && (same ? 1 : -1) == sx;
    });
  };
  for (int sx : {1, -1}) {
    PrescribedMotion pz, px, py;
    pz.nodes = px.nodes = py.nodes = top(sx);
    pz.component = 2;
    pz.curve = crush;
    px.component = 0;
    px.curve = sx > 0 ? plus : minus;
    py.component = 1;
    py.curve = sx > 0 ? plus : minus;
    for (PrescribedMotion* p : {&pz, &px, &py}) {
      p->kind = MotionKind::displacement;
      m.prescribed.push_back(*p);
    }
  }
  m.controls.end_time = T;
  m.finalize();
  Solver s(m);
  double lowest = 0;
  while (s.state().time < T) {
    s.cycle();
    lowest = std::min(lowest, s.state().energy.hourglass);
  }
  EXPECT_GT(s.state().energy.hourglass, 0.0);
  EXPECT_GT(lowest, -1e-9);
}

// The warm-started eigen-decomposition the foams use every cycle: from a basis a few degrees off
// the true principal axes it reaches the eigenpairs of the cold Jacobi solver (Golub & Van Loan
// 8.5) to round-off, keeps the columns in the order of the starting basis, and stays orthonormal.
TEST(FoamEigen, WarmStartConvergesAndKeepsTheDirectionOrder) {
  // A = R diag(0.3, 1.0, 2.5) R^T with R a rotation about an oblique axis.
  const double lam[3] = {0.3, 1.0, 2.5};
  const double ax[3] = {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  auto rot = [&](double ang, double r[3][3]) {
    const double c = std::cos(ang), s = std::sin(ang), t = 1 - c;
    const double x = ax[0], y = ax[1], z = ax[2];
    const double m[3][3] = {{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
                            {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
                            {t * x * z - s * y, t * y * z + s * x, t * z * z + c}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
  };
  double r[3][3], a[3][3] = {};
  rot(0.7, r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) a[i][j] += r[i][k] * lam[k] * r[j][k];
  double v[3][3];
  rot(0.7 + 0.08, v);  // start 4.6 degrees off
  double w[3];
  symmetric_eigen3_from(a, w, v);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(w[k], lam[k], 1e-12) << k;  // column k still belongs to eigenvalue k
    for (int i = 0; i < 3; ++i) {
      double av = 0;
      for (int j = 0; j < 3; ++j) av += a[i][j] * v[j][k];
      EXPECT_NEAR(av, w[k] * v[i][k], 1e-7);  // the solver stops at 1e-8 relative off-diagonal
    }
    for (int l = 0; l < 3; ++l) {
      double dot = 0;
      for (int i = 0; i < 3; ++i) dot += v[i][k] * v[i][l];
      EXPECT_NEAR(dot, k == l ? 1.0 : 0.0, 1e-13);
    }
  }
  // Repeated eigenvalues (an undeformed foam, B = I): the starting basis is already a solution
  // and is kept as it is.
  const double id[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double v2[3][3];
  rot(0.3, v2);
  double v2c[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v2c[i][j] = v2[i][j];
  symmetric_eigen3_from(id, w, v2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_EQ(v2[i][j], v2c[i][j]);
}

namespace {

// Central-difference free vibration of one plantar-tissue element held crushed by constant
// external forces (to 40 % of its height unless `path` says otherwise), run on the element kernel
// alone. Returns the element's step estimate (dt_est), for a run at ratio * dt_est the largest
// excursion of the height from the crushed one divided by the height's starting amplitude
// 2 v0 / omega (growth), and the height's successive positive peaks about the crushed height.
struct CrushedRun {
  double dt_est = 0;
  double growth = 0;
  std::vector<double> peaks;
};

CrushedRun crushed_vibration(int elform, double ratio, std::vector<double> path = {0.3, 0.6, 0.598},
                             double q2 = 0.0, int steps = 400) {
  const double L = 0.01, rho = 1000;
  const Material mat = plantar();
  HexBlock b;
  b.part = b.material = 0;
  b.full_integration = elform == 2;
  b.elem_id = {1};
  b.conn = {0, 1, 2, 3, 4, 5, 6, 7};
  b.resize_state();
  const double nx[8] = {0, 1, 1, 0, 0, 1, 1, 0}, ny[8] = {0, 0, 1, 1, 0, 0, 1, 1},
               nz[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  double x0[8], y0[8], z0[8], x[8], y[8], z[8], vx[8] = {}, vy[8] = {}, vz[8] = {};
  for (int n = 0; n < 8; ++n) {
    x0[n] = x[n] = L * nx[n];
    y0[n] = y[n] = L * ny[n];
    z0[n] = L * nz[n];
  }
  b.volume0[0] = L * L * L;
  foam_prepare(b, x0, y0, z0);
  HexMaterial hm;
  hm.mat = &mat;
  HexKernelArgs a{x, y, z, vx, vy, vz, 1e-7, 1e-7, 0.0, q2};
  std::vector<double> f(24);
  // Loaded along the path and eased back at its end: inside the hysteresis band, where a small
  // vibration follows the hysteresis slope both ways.
  for (double e : path) {
    for (int n = 0; n < 8; ++n) z[n] = (1 - e) * L * nz[n];
    foam_hex_forces(b, hm, a, 0, 1, f.data());
  }
  const std::vector<double> f_ext = f;  // holds the crushed shape in equilibrium
  CrushedRun out;
  out.dt_est = b.dt_stable[0];
  // The uniaxial mode: the two faces apart at +-v0.
  const double m_node = rho * L * L * L / 8, v0 = 1e-4;
  const double omega = 2.0 / out.dt_est;  // the estimate, if right, is 2 / omega_max
  for (int n = 0; n < 8; ++n) vz[n] = nz[n] > 0 ? v0 : -v0;
  const double h0 = z[4] - z[0], amp = 2 * v0 / omega, dt = ratio * out.dt_est;
  a.dt_prev = a.dt_prev2 = dt;
  double u_prev2 = 0, u_prev = 0;
  for (int it = 0; it < steps; ++it) {
    for (int n = 0; n < 8; ++n) z[n] += dt * vz[n];
    foam_hex_forces(b, hm, a, 0, 1, f.data());
    for (int n = 0; n < 8; ++n) vz[n] += dt * (f_ext[3 * n + 2] - f[3 * n + 2]) / m_node;
    const double u = z[4] - z[0] - h0;
    out.growth = std::max(out.growth, std::abs(u) / amp);
    if (it >= 2 && u_prev > u_prev2 && u_prev >= u && u_prev > 0) out.peaks.push_back(u_prev);
    u_prev2 = u_prev;
    u_prev = u;
  }
  return out;
}

}  // namespace

// The step of a crushed foam element is the step of its initial shape: each principal
// direction carries a nominal stress (per initial area) of its own nominal strain, so its
// stiffness is HS A0 / L0 at any stretch, and the free-free element's highest frequency is
// omega = 2 sqrt(HS / rho0) / L0 (a two-mass oscillator, Belytschko, Liu and Moran, Nonlinear
// Finite Elements, 2000, 6.3). An element crushed to 40 % of its height must report
// dt = L0 sqrt(rho0 / HS), not 40 % of it (before, it did, and crushed pads took mass scaling);
// the estimate is also the true limit: at 0.95 of it the vibration stays bounded, at 1.05 of it
// the vibration grows without bound. Both the one-point and the fully integrated element.
TEST(FoamSolid, CrushedElementKeepsTheStepOfItsInitialShape) {
  const double L = 0.01, hs = 90e6, rho = 1000;
  for (int elform : {1, 2}) {
    SCOPED_TRACE(elform);
    const CrushedRun stable = crushed_vibration(elform, 0.95);
    EXPECT_NEAR(stable.dt_est, L * std::sqrt(rho / hs), 1e-9 * L * std::sqrt(rho / hs));
    EXPECT_LT(stable.growth, 5.0);
    EXPECT_GT(stable.growth, 0.5);  // it did vibrate
    EXPECT_GT(crushed_vibration(elform, 1.05).growth, 1e3);
  }
}

// The linear bulk viscosity damps a crushed foam element as it damps the element's initial shape.
// In a uniaxial crush to height h its pressure rho lc q2 c_wave (-tr D), c_wave = c lc / lc0
// (fe/foam_kernel.hpp), is a force rho0 q2 c A0 dh/dt on the faces: a dashpot whose damping
// ratio against the mode omega = 2 c / L0 is q2 at any crush. Acting in compression only, it
// takes a factor exp(-pi q2) off the amplitude per period (half a period of damping at ratio q2;
// Belytschko, Liu and Moran 2000, 6.3, for the damped two-mass oscillator). Held at 40 % of its
// height (the hysteresis slope) and at 1.2 % (deep in the lock-up, 69 times stiffer) the element
// must lose the same share per period. With the wave speed c in the viscosity the damping ratio
// was q2 L0 / h: 2.5 times the share at 40 % and overdamped, no vibration left, at 1.2 %; that
// step fell as h / (2 q2 c) and broke trl-lateral-4 at level 1 (docs/validation.md).
TEST(FoamSolid, BulkViscosityDampsACrushedElementAsItsInitialShape) {
  const double q2 = 0.06, expected = std::exp(-constants::pi * q2);
  for (int elform : {1, 2}) {
    SCOPED_TRACE(elform);
    auto decay = [&](std::vector<double> path) {
      // 0.05 of the step: some 60 steps per period, where the central difference is exact to a
      // fraction of a percent.
      const CrushedRun r = crushed_vibration(elform, 0.05, path, q2, 1500);
      EXPECT_GE(r.peaks.size(), 6u);
      if (r.peaks.size() < 6) return 0.0;
      return std::pow(r.peaks[5] / r.peaks[0], 1.0 / 5.0);
    };
    const double at40 = decay({0.3, 0.6, 0.598});
    const double at1 = decay({0.3, 0.6, 0.9, 0.99, 0.988});
    EXPECT_NEAR(at40, expected, 0.02 * expected);
    EXPECT_NEAR(at1, expected, 0.02 * expected);
  }
}
