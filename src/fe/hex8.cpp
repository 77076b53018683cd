#include "fe/hex8.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "fe/foam.hpp"
#include "fe/hex_shape.hpp"
#include "fe/j2.hpp"
#include "fe/lanes.hpp"

namespace legsim {

using hex_shape::kEta;
using hex_shape::kXi;
using hex_shape::kZeta;

void HexBlock::resize_state() {
  const size_t n = size();
  for (auto& s : stress) s.assign(n, 0.0);
  plastic_strain.assign(n, 0.0);
  hg_force.assign(12 * n, 0.0);
  hg_power.assign(n, 0.0);
  volume.assign(n, 0.0);
  volume0.assign(n, 0.0);
  bulk_q.assign(n, 0.0);
  dt_stable.assign(n, 0.0);
  d_internal.assign(n, 0.0);
  d_hourglass.assign(n, 0.0);
  hourglass_energy.assign(n, 0.0);
  alive.assign(n, 1);
  history.assign(6 * n, 0.0);
  if (region.size() != n) region.assign(n, 0);
}

double hex_centre_gradients(const double xe[8], const double ye[8], const double ze[8],
                            double b[3][8]) {
  return hex_shape::centre_gradients(xe, ye, ze, b);
}

double hex_volume_exact(const double xe[8], const double ye[8], const double ze[8]) {
  const double g = 1.0 / std::sqrt(3.0);
  double vol = 0;
  for (int a = 0; a < 8; ++a) {
    const double xi = (a & 1 ? g : -g), eta = (a & 2 ? g : -g), zeta = (a & 4 ? g : -g);
    double j[3][3] = {};
    for (int n = 0; n < 8; ++n) {
      const double dxi = 0.125 * kXi[n] * (1 + kEta[n] * eta) * (1 + kZeta[n] * zeta);
      const double deta = 0.125 * kEta[n] * (1 + kXi[n] * xi) * (1 + kZeta[n] * zeta);
      const double dzeta = 0.125 * kZeta[n] * (1 + kXi[n] * xi) * (1 + kEta[n] * eta);
      const double p[3] = {xe[n], ye[n], ze[n]};
      for (int i = 0; i < 3; ++i) {
        j[i][0] += p[i] * dxi;
        j[i][1] += p[i] * deta;
        j[i][2] += p[i] * dzeta;
      }
    }
    vol += j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) -
           j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
           j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
  }
  return vol;  // Gauss weights are 1
}

namespace {

// The kernel works on a batch of W elements at once, one per lane (fe/lanes.hpp). A batch is W
// consecutive elements of the block; the last, partial batch of a call repeats its first element
// in the spare lanes and stores only its own.
//
// The node-wise sums all go through one 8-point Walsh-Hadamard transform per nodal field. The
// eight vectors 1, xi, eta, zeta, xi eta, eta zeta, zeta xi, xi eta zeta over the nodes are
// orthogonal (they are the Hadamard basis, FB 1981 section 3), so the transform of the
// coordinates gives at once the centre Jacobian (the xi, eta, zeta terms, over 8) and the
// hourglass projections h_m = Gamma_m . x; of the velocities, the velocity gradient in natural
// coordinates and Gamma_m . v. With b_I = J^-T xi_I / 8 the FB hourglass shape vectors
// g_mI = Gamma_mI - h_m . b_I need never be formed: Sum_I v_I g_mI = Gamma_m . v - L h_m with
// L = Jv J^-1, and the nodal force Sum_j P_ij b_jI + Sum_m Q_mi g_mI is the inverse transform of
// (0, (P - Sum_m Q_m h_m^T) J^-T / 8, Q_m). That replaces every 8-node loop with 24 additions.
using lanes::dlanes;
using lanes::gather;
using lanes::splat;
using lanes::vabs;
using lanes::vcbrt;
using lanes::vmax;
using lanes::vsqrt;
using lanes::W;

struct KernelConsts {
  ElasticConstants ec;
  Hardening hard;
  bool plastic, stiff_hg;
  double qh, c_wave, c_bound, rho0, fail, pwave;
};

// Hadamard index of each node (LS-DYNA order): bit 0 set where xi = +1, bit 1 eta, bit 2 zeta.
constexpr int kBin[8] = {0, 1, 3, 2, 4, 5, 7, 6};
// Hadamard coefficients of the FB hourglass base vectors xi eta, eta zeta, zeta xi, xi eta zeta.
constexpr int kMode[4] = {3, 6, 5, 7};

// u[S] <- Sum_I u[I] prod_{k in S} s_k(I), s_k = -1 or +1 as bit k of I is clear or set.
inline void hadamard(dlanes (&u)[8]) {
  for (int bit : {1, 2, 4})
    for (int lo : {0, 1, 2, 3, 4, 5, 6, 7})
      if (!(lo & bit)) {
        const dlanes a = u[lo], c = u[lo | bit];
        u[lo] = c + a;
        u[lo | bit] = c - a;
      }
}

// The inverse of hadamard() times 8: u[I] <- Sum_S u[S] prod_{k in S} s_k(I).
inline void hadamard_inverse(dlanes (&u)[8]) {
  for (int bit : {1, 2, 4})
    for (int lo : {0, 1, 2, 3, 4, 5, 6, 7})
      if (!(lo & bit)) {
        const dlanes a = u[lo], c = u[lo | bit];
        u[lo] = a - c;
        u[lo | bit] = a + c;
      }
}

// Adjugate and determinant of a 3x3 matrix: ad = det j^-1.
inline dlanes adjugate(const dlanes (&j)[3][3], dlanes (&ad)[3][3]) {
  ad[0][0] = j[1][1] * j[2][2] - j[1][2] * j[2][1];
  ad[1][0] = j[1][2] * j[2][0] - j[1][0] * j[2][2];
  ad[2][0] = j[1][0] * j[2][1] - j[1][1] * j[2][0];
  ad[0][1] = j[0][2] * j[2][1] - j[0][1] * j[2][2];
  ad[0][2] = j[0][1] * j[1][2] - j[0][2] * j[1][1];
  ad[1][1] = j[0][0] * j[2][2] - j[0][2] * j[2][0];
  ad[1][2] = j[0][2] * j[1][0] - j[0][0] * j[1][2];
  ad[2][1] = j[0][1] * j[2][0] - j[0][0] * j[2][1];
  ad[2][2] = j[0][0] * j[1][1] - j[0][1] * j[1][0];
  return j[0][0] * ad[0][0] + j[0][1] * ad[1][0] + j[0][2] * ad[2][0];
}

// The block's arrays, taken once per call.
struct BlockView {
  const int32_t* conn;
  double* stress[6];
  double *ep, *hg_force, *hg_power, *volume, *bulk_q, *dt_stable, *d_internal, *d_hourglass;
  const double* volume0;
  uint8_t* alive;
  double* force;  // the block's first force slot
  size_t n;       // elements in the block: the stride of hg_force's slots
};

// Elements [e0, e0 + count), count <= W (count == W when kFull).
template <bool kFull>
void hex_batch(const BlockView& b, const KernelConsts& k, const HexKernelArgs& a, size_t e0,
               int count, HexKernelStatus& status) {
  const double dt = a.dt_prev;
  size_t el[W];
  for (int l = 0; l < W; ++l) el[l] = e0 + (kFull || l < count ? l : 0);
  // Each access also asks for the line of the batch four ahead: the block's state is some 25
  // streams, more than the hardware prefetcher follows (as fe/foam_batch.cpp).
  const size_t ahead = std::min(e0 + 4 * W, b.n - 1);
  auto load = [&](const double* p) { return lanes::load_batch<kFull>(p, e0, el, ahead); };
  auto store = [&](double* p, dlanes v) {
    if constexpr (kFull) {
      std::memcpy(p + e0, &v, sizeof v);
      __builtin_prefetch(p + ahead, 1);
    } else {
      for (int l = 0; l < count; ++l) p[e0 + l] = v[l];
    }
  };

  // Nodal coordinates and velocities in Hadamard order, transformed.
  dlanes xh[3][8], vh[3][8];
  {
    // The hardware's gather instructions measured slower here than these lane inserts.
    const int32_t* conn = b.conn + 8 * e0;
#pragma GCC unroll 8
    for (int n = 0; n < 8; ++n) {
      size_t q[W];
      for (int l = 0; l < W; ++l)
        q[l] = static_cast<size_t>(conn[8 * (kFull ? l : el[l] - e0) + n]);
      const int h = kBin[n];
      xh[0][h] = gather(a.x, q);
      xh[1][h] = gather(a.y, q);
      xh[2][h] = gather(a.z, q);
      vh[0][h] = gather(a.vx, q);
      vh[1][h] = gather(a.vy, q);
      vh[2][h] = gather(a.vz, q);
    }
  }
  for (int i = 0; i < 3; ++i) {
    hadamard(xh[i]);
    hadamard(vh[i]);
  }

  // Strain rate over the last step at the mid-step configuration. The centre Jacobian is linear
  // in the coordinates, so J(mid) = J(n) - dt/2 Jv with Jv the velocities' natural gradient, and
  // the velocity gradient is L = Jv J(mid)^-1 (no shape-function gradients needed at mid-step).
  dlanes jn[3][3], jv[3][3], jm[3][3];
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      jn[i][c] = 0.125 * xh[i][1 << c];
      jv[i][c] = 0.125 * vh[i][1 << c];
      jm[i][c] = jn[i][c] - (0.5 * dt) * jv[i][c];
    }
  // Both inverses from one division; a non-positive determinant gives a zero inverse.
  // ji[j][i] = d xi_j / d x_i; volumes 8 det J.
  dlanes jmi[3][3], jni[3][3];
  const dlanes dm = adjugate(jm, jmi), dn = adjugate(jn, jni);
  const dlanes zero = splat(0.0), one = splat(1.0);
  const dlanes vm = 8.0 * dm, vn = 8.0 * dn;
  const auto m_pos = dm > zero, n_pos = dn > zero;
  const dlanes pm = m_pos ? dm : one, pn = n_pos ? dn : one;
  const dlanes r = one / (pm * pn);
  const dlanes fm = m_pos ? r * pn : zero, fn = n_pos ? r * pm : zero;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      jmi[i][c] *= fm;
      jni[i][c] *= fn;
    }
  dlanes lg[3][3];
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c)
      lg[i][c] = jv[i][0] * jmi[0][c] + jv[i][1] * jmi[1][c] + jv[i][2] * jmi[2][c];

  // Jaumann rotation of the old stress, elastic predictor, radial return.
  dlanes s_old[6], s[6], d[6];
  for (int c = 0; c < 6; ++c) s_old[c] = load(b.stress[c]);
  {
    d[0] = lg[0][0];
    d[1] = lg[1][1];
    d[2] = lg[2][2];
    d[3] = 0.5 * (lg[0][1] + lg[1][0]);
    d[4] = 0.5 * (lg[1][2] + lg[2][1]);
    d[5] = 0.5 * (lg[2][0] + lg[0][2]);
    const dlanes w01 = 0.5 * (lg[0][1] - lg[1][0]), w12 = 0.5 * (lg[1][2] - lg[2][1]),
                 w20 = 0.5 * (lg[2][0] - lg[0][2]);
    const dlanes sxx = s_old[0], syy = s_old[1], szz = s_old[2], sxy = s_old[3], syz = s_old[4],
                 szx = s_old[5];
    // sigma + dt (W sigma - sigma W), W = [[0, w01, -w20], [-w01, 0, w12], [w20, -w12, 0]]
    s[0] = sxx + dt * 2.0 * (w01 * sxy - w20 * szx);
    s[1] = syy + dt * 2.0 * (-w01 * sxy + w12 * syz);
    s[2] = szz + dt * 2.0 * (w20 * szx - w12 * syz);
    s[3] = sxy + dt * (w01 * (syy - sxx) + w12 * szx - w20 * syz);
    s[4] = syz + dt * (w12 * (szz - syy) - w01 * szx + w20 * sxy);
    s[5] = szx + dt * (w20 * (sxx - szz) + w01 * syz - w12 * sxy);
    const dlanes lam = (k.ec.lambda * dt) * (d[0] + d[1] + d[2]);
    const double m2 = 2.0 * k.ec.mu * dt;
    s[0] += lam + m2 * d[0];
    s[1] += lam + m2 * d[1];
    s[2] += lam + m2 * d[2];
    s[3] += m2 * d[3];
    s[4] += m2 * d[4];
    s[5] += m2 * d[5];
  }
  if (k.plastic) {
    const dlanes ep = load(b.ep);
    dlanes dep;
    if (!k.hard.curve) {
      const double denom = 1.0 / (3.0 * k.ec.mu + k.hard.modulus), mu3 = 3.0 * k.ec.mu;
      const dlanes p = (s[0] + s[1] + s[2]) * (1.0 / 3.0);
      const dlanes a0 = s[0] - p, a1 = s[1] - p, a2 = s[2] - p;
      const dlanes j2 =
          1.5 * (a0 * a0 + a1 * a1 + a2 * a2 + 2.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
      const dlanes sy = k.hard.sigma_y0 + k.hard.modulus * ep;
      // A batch that stays elastic needs neither the root nor the division: a first test on
      // squares, widened so that it never misses a lane that the exact test q > sy yields.
      const auto maybe = j2 > (1.0 - 1e-12) * (sy * sy) || sy < zero;
      bool any = false;
      for (int l = 0; l < W; ++l) any |= maybe[l] != 0;
      dep = zero;
      if (any) {
        const dlanes q = vsqrt(j2);
        const dlanes over = q - sy;
        const auto yields = over > zero;
        dep = yields ? over * denom : zero;
        // Lanes that do not yield keep their trial stress to the bit, whatever their neighbours.
        const dlanes f = one - mu3 * dep / q;
        s[0] = yields ? p + f * a0 : s[0];
        s[1] = yields ? p + f * a1 : s[1];
        s[2] = yields ? p + f * a2 : s[2];
        for (int c = 3; c < 6; ++c) s[c] = yields ? f * s[c] : s[c];
      }
    } else {
      for (int l = 0; l < W; ++l) {
        double sl[6] = {s[0][l], s[1][l], s[2][l], s[3][l], s[4][l], s[5][l]};
        double e = ep[l];
        dep[l] = j2_return(k.ec, k.hard, sl, e);
        for (int c = 0; c < 6; ++c) s[c][l] = sl[c];
      }
    }
    store(b.ep, ep + dep);
  }

  // Stable step (element eigenvalue bound, see hex_forces), bulk viscosity, work of the step.
  // G = Sum_I b_I b_I^T = J^-T J^-1 / 8 at t(n), since Sum_I xi_I xi_I^T = 8 I.
  dlanes g[3][3];
  for (int i = 0; i < 3; ++i)
    for (int c = i; c < 3; ++c)
      g[i][c] = 0.125 * (jni[0][i] * jni[0][c] + jni[1][i] * jni[1][c] + jni[2][i] * jni[2][c]);
  const dlanes trg = g[0][0] + g[1][1] + g[2][2];
  const dlanes a01 = vabs(g[0][1]), a02 = vabs(g[0][2]), a12 = vabs(g[1][2]);
  const dlanes gmax = vmax(g[0][0] + a01 + a02, vmax(g[1][1] + a01 + a12, g[2][2] + a02 + a12));
  const dlanes lc = one / vsqrt(2.0 * gmax);
  const dlanes trd = d[0] + d[1] + d[2];
  const dlanes v_ok = n_pos ? vn : one;
  const dlanes v0 = load(b.volume0);
  // 1 / V = fn / 8.
  const dlanes rho = (k.rho0 * v0) * (n_pos ? 0.125 * fn : one);
  const dlanes comp = trd < zero ? -trd : zero;
  const dlanes q = rho * lc * (a.q1 * lc * comp * comp + (a.q2 * k.c_wave) * comp);
  const dlanes qv = comp > zero ? a.q1 * lc * comp + a.q2 * k.c_wave : zero;
  // c^2 rho0 / rho, with rho0 / rho = V / V0.
  const dlanes cs2 = (k.c_bound * k.c_bound) * (v_ok / v0);
  store(b.dt_stable, lc / (qv + vsqrt(qv * qv + cs2)));
  const dlanes vol_mid = vm > zero ? vm : v_ok;
  {
    dlanes w = zero;
    for (int c = 0; c < 3; ++c) w += 0.5 * (s_old[c] + s[c]) * d[c];
    for (int c = 3; c < 6; ++c) w += (s_old[c] + s[c]) * d[c];
    const dlanes q_old = load(b.bulk_q);
    w -= 0.5 * (q_old + q) * trd;
    store(b.d_internal, w * vol_mid * dt);
  }
  store(b.bulk_q, q);
  store(b.volume, vn);
  for (int c = 0; c < 6; ++c) store(b.stress[c], s[c]);

  // Generalized hourglass forces hg[m][i] (FB 1981 eq. 20 base vectors, orthogonal to the
  // linear field) and A = Sum_m hg_m h_m^T, their share of the gradient term.
  dlanes hg[4][3], am[3][3];
  if (k.qh > 0) {
    // Velocity gradient at t(n), L = Jv J(n)^-1; hourglass rates qd_m = Gamma_m . v - L h_m.
    dlanes ln[3][3], qd[4][3];
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c)
        ln[i][c] = jv[i][0] * jni[0][c] + jv[i][1] * jni[1][c] + jv[i][2] * jni[2][c];
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) {
        const int h = kMode[m];
        qd[m][i] = vh[i][h] - (ln[i][0] * xh[0][h] + ln[i][1] * xh[1][h] + ln[i][2] * xh[2][h]);
      }
    // The stored generalized forces, 12 per element.
    dlanes st[4][3];
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) st[m][i] = load(b.hg_force + (3 * m + i) * b.n);
    // Energy: the stiffness form stores the spring energy (trapezoidal, exact for a linear
    // spring and, with the kinetic energy m v(n-1/2).v(n+1/2) / 2, conserved as central
    // differences do). The viscous form's force(n) is booked one cycle late, when the velocity
    // after it is known: it acts over the averaged step with the mean of v(n-1/2) and v(n+1/2).
    if (k.stiff_hg) {
      // Sum_I b_I . b_I = trace G.
      const dlanes kh = (k.qh * k.pwave / 24.0) * vn * trg;
      dlanes w = zero;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) {
          const dlanes inc = kh * dt * qd[m][i];
          hg[m][i] = st[m][i] + inc;
          w += (st[m][i] + 0.5 * inc) * qd[m][i] * dt;
        }
      store(b.d_hourglass, w);
    } else {
      dlanes p_after = zero;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) p_after += st[m][i] * qd[m][i];
      store(b.d_hourglass, (0.25 * (a.dt_prev2 + dt)) * (load(b.hg_power) + p_after));
      const dlanes c13 = vcbrt(vn);
      const dlanes cv = (0.25 * k.qh * k.c_wave) * rho * (c13 * c13);
      dlanes p_before = zero;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) {
          hg[m][i] = cv * qd[m][i];
          p_before += hg[m][i] * qd[m][i];
        }
      store(b.hg_power, p_before);
    }
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) store(b.hg_force + (3 * m + i) * b.n, hg[m][i]);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c)
        am[i][c] = hg[0][i] * xh[c][kMode[0]] + hg[1][i] * xh[c][kMode[1]] +
                   hg[2][i] * xh[c][kMode[2]] + hg[3][i] * xh[c][kMode[3]];
  } else {
    store(b.d_hourglass, zero);
    for (auto& r : hg)
      for (dlanes& v : r) v = zero;
    for (auto& r : am)
      for (dlanes& v : r) v = zero;
  }

  // Nodal forces f_I = V (sigma - q I) b_I + Sum_m hg_m g_mI, by the inverse transform of
  // their Hadamard coefficients: R J^-T / 8 with R = V (sigma - q I) - A for xi, eta, zeta, the
  // generalized hourglass forces for the four modes, zero for the constant (the forces balance).
  dlanes fh[3][8];
  {
    const dlanes p[3][3] = {
        {vn * (s[0] - q) - am[0][0], vn * s[3] - am[0][1], vn * s[5] - am[0][2]},
        {vn * s[3] - am[1][0], vn * (s[1] - q) - am[1][1], vn * s[4] - am[1][2]},
        {vn * s[5] - am[2][0], vn * s[4] - am[2][1], vn * (s[2] - q) - am[2][2]}};
    for (int i = 0; i < 3; ++i) {
      fh[i][0] = zero;
      for (int c = 0; c < 3; ++c)
        fh[i][1 << c] = 0.125 * (p[i][0] * jni[c][0] + p[i][1] * jni[c][1] + p[i][2] * jni[c][2]);
      for (int m = 0; m < 4; ++m) fh[i][kMode[m]] = hg[m][i];
    }
  }
  for (int i = 0; i < 3; ++i) hadamard_inverse(fh[i]);

  // Write the force slots; dead, eroding and inverted elements carry nothing.
  if constexpr (kFull)
    lanes::prefetch_lines<1>(b.force + 24 * std::min(e0 + 2 * W, b.n - W), 24 * W);
  for (int l = 0; l < count; ++l) {
    const size_t e = e0 + l;
    double* out = b.force + 24 * e;
    bool carries = b.alive[e] != 0;
    if (carries && !(vn[l] > 0)) {
      if (status.inverted < 0) status.inverted = static_cast<int64_t>(e);
      b.dt_stable[e] = 0;
      carries = false;
    }
    if (carries && k.fail > 0 && b.ep[e] >= k.fail) {
      // Erosion by effective plastic strain: stop carrying load, keep the mass on the nodes.
      b.alive[e] = 0;
      carries = false;
    }
    if (!b.alive[e]) {
      for (int c = 0; c < 6; ++c) b.stress[c][e] = 0.0;
      b.d_internal[e] = b.d_hourglass[e] = 0.0;
      b.dt_stable[e] = 1e30;
    }
    if (carries)
      for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) out[3 * n + i] = fh[i][kBin[n]][l];
    else
      for (int c = 0; c < 24; ++c) out[c] = 0.0;
  }
}

}  // namespace

HexKernelStatus hex_forces(HexBlock& b, const HexMaterial& hm, const HexKernelArgs& a, size_t begin,
                           size_t end, double* force) {
  // Foams take a total-Lagrangian stress that survives crushing (fe/foam.hpp).
  if (is_foam(hm.mat->kind)) return foam_hex_forces(b, hm, a, begin, end, force);
  HexKernelStatus status;
  const Material& mat = *hm.mat;
  KernelConsts k{ElasticConstants(mat),
                 Hardening{},
                 mat.kind == MaterialKind::j2_plastic,
                 b.hourglass.form == HourglassForm::stiffness,
                 b.hourglass.coefficient,
                 mat.wave_speed(),
                 0.0,
                 mat.density,
                 mat.failure_strain,
                 mat.p_wave_modulus()};
  k.hard.sigma_y0 = mat.yield_stress;
  k.hard.modulus = mat.hardening_modulus();
  k.hard.curve = hm.hardening;
  // Stable step from a bound on the element's largest eigenfrequency (Irons & Treharne 1971: no
  // mesh frequency exceeds the largest element frequency). With G = sum_I b_I b_I^T and g its
  // largest eigenvalue (Gershgorin bound), u.K.u <= V (3 lambda + 2 mu) g |u|^2, so
  // omega^2 <= 8 (3 lambda + 2 mu) g / rho; exact for a cube. The common L / c estimate (c from
  // lambda + 2 mu) is 1.36 times larger at nu = 0.3 and lets a free element diverge.
  k.c_bound = std::sqrt((2.0 * k.ec.mu + 3.0 * std::max(k.ec.lambda, 0.0)) / mat.density);
  const BlockView v{b.conn.data(),
                    {b.stress[0].data(), b.stress[1].data(), b.stress[2].data(), b.stress[3].data(),
                     b.stress[4].data(), b.stress[5].data()},
                    b.plastic_strain.data(),
                    b.hg_force.data(),
                    b.hg_power.data(),
                    b.volume.data(),
                    b.bulk_q.data(),
                    b.dt_stable.data(),
                    b.d_internal.data(),
                    b.d_hourglass.data(),
                    b.volume0.data(),
                    b.alive.data(),
                    force + 24 * b.offset,
                    b.size()};
  size_t e = begin;
  for (; e + W <= end; e += W) hex_batch<true>(v, k, a, e, W, status);
  if (e < end) hex_batch<false>(v, k, a, e, static_cast<int>(end - e), status);
  return status;
}

}  // namespace legsim
