// The vectorised hexahedron kernel against a direct, element-by-element evaluation of the
// Flanagan-Belytschko formulas (Flanagan & Belytschko, IJNME 17, 1981: b_I from the centre
// Jacobian, eq. 13; hourglass shape vectors g_mI = Gamma_mI - (Gamma_m . x) . b_I, eq. 20;
// f_I = V sigma b_I + Sum_m Q_m g_mI), Jaumann rate, bulk viscosity and radial return
// (fe/j2.hpp). The kernel reaches the same numbers by another route (a Walsh-Hadamard transform
// of the nodal fields, no per-node shape vectors), on batches of elements in vector lanes with a
// partial last batch; every element here must agree with the direct formulas to rounding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "fe/hex8.hpp"
#include "fe/j2.hpp"

using namespace legsim;

namespace {

constexpr double kXi[3][8] = {
    {-1, 1, 1, -1, -1, 1, 1, -1}, {-1, -1, 1, 1, -1, -1, 1, 1}, {-1, -1, -1, -1, 1, 1, 1, 1}};

// Gamma_m = xi eta, eta zeta, zeta xi, xi eta zeta at the nodes.
double gamma_mode(int m, int n) {
  const double a = kXi[0][n], b = kXi[1][n], c = kXi[2][n];
  return m == 0 ? a * b : m == 1 ? b * c : m == 2 ? c * a : a * b * c;
}

struct Reference {
  double stress[6];
  double ep;
  double force[24];
  double hg[12];
  double hg_power;
  double volume, dt_stable, d_internal, d_hourglass, bulk_q;
};

// One element by the textbook route. x: positions at t(n), v: velocities at t(n-1/2).
Reference direct(const Material& mat, const HourglassControl& hgc, const double x[3][8],
                 const double v[3][8], const double s_old[6], double ep_old, const double st[12],
                 double hg_power_old, double q_old, double v0, double dt, double dt2, double q1,
                 double q2, const Curve* curve) {
  Reference r{};
  const ElasticConstants ec(mat);
  const double lam = ec.lambda, mu = ec.mu;
  // Velocity gradient at mid-step, L_ij = Sum_I v_iI b_jI(x - dt/2 v).
  double xm[3][8], bm[3][8], bn[3][8];
  for (int i = 0; i < 3; ++i)
    for (int n = 0; n < 8; ++n) xm[i][n] = x[i][n] - 0.5 * dt * v[i][n];
  const double vol_mid = hex_centre_gradients(xm[0], xm[1], xm[2], bm);
  const double vol = hex_centre_gradients(x[0], x[1], x[2], bn);
  double l[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int n = 0; n < 8; ++n) l[i][j] += v[i][n] * bm[j][n];
  double d[3][3], w[3][3], s[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      d[i][j] = 0.5 * (l[i][j] + l[j][i]);
      w[i][j] = 0.5 * (l[i][j] - l[j][i]);
    }
  const int vi[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {2, 0}};
  for (int c = 0; c < 6; ++c) s[vi[c][0]][vi[c][1]] = s[vi[c][1]][vi[c][0]] = s_old[c];
  // Jaumann: sigma' = sigma + dt (W sigma - sigma W) + dt C : D.
  const double trd = d[0][0] + d[1][1] + d[2][2];
  double sn[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double ws = 0;
      for (int k = 0; k < 3; ++k) ws += w[i][k] * s[k][j] - s[i][k] * w[k][j];
      sn[i][j] = s[i][j] + dt * ws + dt * (2 * mu * d[i][j] + (i == j ? lam * trd : 0.0));
    }
  double sv[6];
  for (int c = 0; c < 6; ++c) sv[c] = sn[vi[c][0]][vi[c][1]];
  r.ep = ep_old;
  if (mat.kind == MaterialKind::j2_plastic) {
    Hardening h;
    h.sigma_y0 = mat.yield_stress;
    h.modulus = mat.hardening_modulus();
    h.curve = curve;
    j2_return(ec, h, sv, r.ep);
  }
  std::copy(sv, sv + 6, r.stress);
  r.volume = vol;
  // Stable step: Gershgorin bound on the largest eigenvalue of G = Sum_I b_I b_I^T.
  double g[3][3] = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int n = 0; n < 8; ++n) g[i][j] += bn[i][n] * bn[j][n];
  double gmax = 0;
  for (int i = 0; i < 3; ++i)
    gmax = std::max(gmax, g[i][i] + std::abs(g[i][(i + 1) % 3]) + std::abs(g[i][(i + 2) % 3]));
  const double lc = 1.0 / std::sqrt(2.0 * gmax);
  const double rho = mat.density * v0 / vol;
  const double c = mat.wave_speed();
  const double comp = std::max(-trd, 0.0);
  r.bulk_q = rho * lc * (q1 * lc * comp * comp + q2 * c * comp);
  const double qv = comp > 0 ? q1 * lc * comp + q2 * c : 0.0;
  const double cb = std::sqrt((2 * mu + 3 * std::max(lam, 0.0)) / mat.density);
  const double cs = cb * std::sqrt(mat.density / rho);
  r.dt_stable = lc / (qv + std::sqrt(qv * qv + cs * cs));
  // Trapezoidal stress power, the shear terms counted twice (d_ij = d_ji).
  double work = 0;
  for (int k = 0; k < 6; ++k)
    work += (k < 3 ? 0.5 : 1.0) * (s_old[k] + sv[k]) * d[vi[k][0]][vi[k][1]];
  work -= 0.5 * (q_old + r.bulk_q) * trd;
  r.d_internal = work * vol_mid * dt;
  // Hourglass: g_mI = Gamma_mI - (Sum_J Gamma_mJ x_J) . b_I.
  double gm[4][8], qd[4][3] = {};
  for (int m = 0; m < 4; ++m) {
    double hx[3] = {};
    for (int i = 0; i < 3; ++i)
      for (int n = 0; n < 8; ++n) hx[i] += gamma_mode(m, n) * x[i][n];
    for (int n = 0; n < 8; ++n)
      gm[m][n] = gamma_mode(m, n) - (hx[0] * bn[0][n] + hx[1] * bn[1][n] + hx[2] * bn[2][n]);
    for (int i = 0; i < 3; ++i)
      for (int n = 0; n < 8; ++n) qd[m][i] += v[i][n] * gm[m][n];
  }
  double hgf[4][3];
  if (hgc.form == HourglassForm::stiffness) {
    double bb = 0;
    for (int i = 0; i < 3; ++i)
      for (int n = 0; n < 8; ++n) bb += bn[i][n] * bn[i][n];
    const double kh = hgc.coefficient * mat.p_wave_modulus() * vol * bb / 24.0;
    r.d_hourglass = 0;
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) {
        const double inc = kh * dt * qd[m][i];
        hgf[m][i] = st[3 * m + i] + inc;
        r.d_hourglass += (st[3 * m + i] + 0.5 * inc) * qd[m][i] * dt;
      }
    r.hg_power = hg_power_old;
  } else {
    double p_after = 0;
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) p_after += st[3 * m + i] * qd[m][i];
    r.d_hourglass = 0.25 * (dt2 + dt) * (hg_power_old + p_after);
    const double cv = 0.25 * hgc.coefficient * rho * c * std::cbrt(vol * vol);
    r.hg_power = 0;
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) {
        hgf[m][i] = cv * qd[m][i];
        r.hg_power += hgf[m][i] * qd[m][i];
      }
  }
  for (int m = 0; m < 4; ++m)
    for (int i = 0; i < 3; ++i) r.hg[3 * m + i] = hgf[m][i];
  // f_I = V (sigma - q I) b_I + Sum_m Q_m g_mI.
  double sq[3][3];
  for (int k = 0; k < 6; ++k) sq[vi[k][0]][vi[k][1]] = sq[vi[k][1]][vi[k][0]] = sv[k];
  for (int i = 0; i < 3; ++i) sq[i][i] -= r.bulk_q;
  for (int n = 0; n < 8; ++n)
    for (int i = 0; i < 3; ++i) {
      double f = 0;
      for (int j = 0; j < 3; ++j) f += vol * sq[i][j] * bn[j][n];
      for (int m = 0; m < 4; ++m) f += hgf[m][i] * gm[m][n];
      r.force[3 * n + i] = f;
    }
  return r;
}

struct Case {
  bool plastic;
  HourglassForm form;
};

class Hex8Kernel : public ::testing::TestWithParam<Case> {};

}  // namespace

// 19 separate distorted elements with random velocities, stresses and stored hourglass forces:
// enough for full batches and a partial last one at any vector width (2, 4 or 8 lanes).
TEST_P(Hex8Kernel, MatchesTheDirectFlanaganBelytschkoFormulas) {
  const Case cs = GetParam();
  const int ne = 19;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Material mat;
  mat.kind = cs.plastic ? MaterialKind::j2_plastic : MaterialKind::elastic;
  mat.density = 7800;
  mat.youngs = 200e9;
  mat.poisson = 0.3;
  mat.yield_stress = 2e8;
  mat.tangent_modulus = 2e9;
  HexBlock b;
  b.hourglass = {cs.form, 0.1};
  std::vector<double> nx(8 * ne), ny(8 * ne), nz(8 * ne), vx(8 * ne), vy(8 * ne), vz(8 * ne);
  const double h = 0.01, dt = 2e-7, dt2 = 1.5e-7, q1 = 1.5, q2 = 0.06;
  for (int e = 0; e < ne; ++e) {
    b.elem_id.push_back(e + 1);
    // Each element its own nodes, listed in a shuffled order of the node array.
    for (int n = 0; n < 8; ++n) b.conn.push_back(8 * (ne - 1 - e) + (3 * n + e) % 8);
  }
  b.resize_state();
  std::vector<double> s_old(6 * ne), ep_old(ne), st_old(12 * ne), hp_old(ne), q_old(ne);
  for (int e = 0; e < ne; ++e) {
    // A compressing or stretching element, sheared, with every hourglass mode excited.
    const double rate = 200.0 * u(rng);
    for (int n = 0; n < 8; ++n) {
      const int32_t k = b.conn[8 * e + n];
      const double p[3] = {h * (0.5 * (kXi[0][n] + 1) + 0.12 * u(rng)) + 0.1 * e,
                           h * (0.5 * (kXi[1][n] + 1) + 0.12 * u(rng)) - 0.03 * e,
                           h * (0.5 * (kXi[2][n] + 1) + 0.12 * u(rng))};
      nx[k] = p[0];
      ny[k] = p[1];
      nz[k] = p[2];
      vx[k] = rate * (p[0] - 0.1 * e) + 30.0 * p[1] + 0.5 * u(rng);
      vy[k] = -0.4 * rate * p[1] + 0.5 * u(rng);
      vz[k] = 20.0 * (p[0] - 0.1 * e) - 0.4 * rate * p[2] + 0.5 * u(rng);
    }
    for (int c = 0; c < 6; ++c) b.stress[c][e] = s_old[6 * e + c] = (e % 3 ? 3e8 : 1e7) * u(rng);
    b.plastic_strain[e] = ep_old[e] = 0.01 * (u(rng) + 1);
    for (int c = 0; c < 12; ++c) b.hg_force[c * ne + e] = st_old[12 * e + c] = 50.0 * u(rng);
    b.hg_power[e] = hp_old[e] = 10.0 * u(rng);
    b.bulk_q[e] = q_old[e] = 1e5 * (u(rng) + 1);
  }
  // Initial volumes a little off the current ones, so the density differs from rho0.
  for (int e = 0; e < ne; ++e) {
    double xe[8], ye[8], ze[8];
    for (int n = 0; n < 8; ++n) {
      const int32_t k = b.conn[8 * e + n];
      xe[n] = nx[k];
      ye[n] = ny[k];
      ze[n] = nz[k];
    }
    b.volume0[e] = 1.02 * hex_volume_exact(xe, ye, ze);
  }
  HexMaterial hm{&mat, nullptr};
  HexKernelArgs a{nx.data(), ny.data(), nz.data(), vx.data(), vy.data(),
                  vz.data(), dt,        dt2,       q1,        q2};
  std::vector<double> force(24 * ne, 0.0);
  // Two calls, as the solver's chunks would split a block, the first ending off a batch boundary
  // only at the block's end: elements [0, 16) then [16, 19).
  hex_forces(b, hm, a, 0, 16, force.data());
  hex_forces(b, hm, a, 16, ne, force.data());
  int yielded = 0;
  for (int e = 0; e < ne; ++e) {
    double x[3][8], v[3][8];
    for (int n = 0; n < 8; ++n) {
      const int32_t k = b.conn[8 * e + n];
      x[0][n] = nx[k];
      x[1][n] = ny[k];
      x[2][n] = nz[k];
      v[0][n] = vx[k];
      v[1][n] = vy[k];
      v[2][n] = vz[k];
    }
    const Reference r = direct(mat, b.hourglass, x, v, &s_old[6 * e], ep_old[e], &st_old[12 * e],
                               hp_old[e], q_old[e], b.volume0[e], dt, dt2, q1, q2, nullptr);
    SCOPED_TRACE("element " + std::to_string(e));
    double smax = 0, fmax = 0, hmax = 0;
    for (double s : r.stress) smax = std::max(smax, std::abs(s));
    for (double f : r.force) fmax = std::max(fmax, std::abs(f));
    for (double g : r.hg) hmax = std::max(hmax, std::abs(g));
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(b.stress[c][e], r.stress[c], 1e-11 * smax);
    EXPECT_NEAR(b.plastic_strain[e], r.ep, 1e-12);
    yielded += b.plastic_strain[e] > ep_old[e];
    for (int c = 0; c < 24; ++c) EXPECT_NEAR(force[24 * e + c], r.force[c], 1e-10 * fmax);
    for (int c = 0; c < 12; ++c) EXPECT_NEAR(b.hg_force[c * ne + e], r.hg[c], 1e-10 * hmax);
    EXPECT_NEAR(b.volume[e], r.volume, 1e-12 * r.volume);
    EXPECT_NEAR(b.dt_stable[e], r.dt_stable, 1e-12 * r.dt_stable);
    EXPECT_NEAR(b.bulk_q[e], r.bulk_q, 1e-10 * std::max(std::abs(r.bulk_q), 1.0));
    EXPECT_NEAR(b.d_internal[e], r.d_internal, 1e-9 * std::abs(r.d_internal) + 1e-12);
    EXPECT_NEAR(b.d_hourglass[e], r.d_hourglass, 1e-9 * std::abs(r.d_hourglass) + 1e-15);
    EXPECT_NEAR(b.hg_power[e], r.hg_power, 1e-9 * std::abs(r.hg_power) + 1e-12);
  }
  // The case must exercise both branches of the return map.
  if (cs.plastic) {
    EXPECT_GT(yielded, 0);
    EXPECT_LT(yielded, ne);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Forms, Hex8Kernel,
    ::testing::Values(Case{false, HourglassForm::stiffness}, Case{false, HourglassForm::viscous},
                      Case{true, HourglassForm::stiffness}, Case{true, HourglassForm::viscous}),
    [](const ::testing::TestParamInfo<Case>& i) {
      return std::string(i.param.plastic ? "J2" : "Elastic") +
             (i.param.form == HourglassForm::stiffness ? "Stiffness" : "Viscous");
    });
