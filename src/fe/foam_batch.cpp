// The one-point foam kernel W elements at a time (fe/lanes.hpp). Every lane does the operations
// of foam_hex_forces_scalar (fe/foam.cpp) in the same order, so its results are that kernel's to
// the bit (tests/shell/test_foam_batch.cpp checks it); only the loops over elements moved into
// the vector lanes, the curve look-ups of the one-dimensional law included. The cube root of the
// viscous hourglass form stays lane by lane (libm's, as the scalar kernel). The Jacobi sweeps
// of the eigen-decomposition run while any lane has not converged; a converged lane, or one
// whose rotation the scalar kernel skips, keeps its values by selection.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "fe/foam.hpp"
#include "fe/foam_kernel.hpp"
#include "fe/foam_lanes.hpp"
#include "fe/hex_shape.hpp"
#include "fe/lanes.hpp"

namespace legsim {

namespace {

using foam_lanes::eigen3_from;
using foam_lanes::law_lanes;
using foam_lanes::mlanes;
using hex_shape::centre_jacobian;
using hex_shape::invert3;
using hex_shape::kEta;
using hex_shape::kGamma;
using hex_shape::kXi;
using hex_shape::kZeta;
using hex_shape::mat_mul3;
using lanes::dlanes;
using lanes::splat;
using lanes::vabs;
using lanes::vsqrt;
using lanes::W;

struct FoamConsts {
  FoamLaw law;
  double rho0, eta, dt;
  bool stiff_hg;
  double qh;
};

// Elements [e0, e0 + count), count <= W (count == W when kFull); spare lanes repeat e0 and
// store nothing.
template <bool kFull>
void foam_batch(HexBlock& b, const FoamConsts& k, const HexKernelArgs& a, size_t e0, int count,
                double* force, HexKernelStatus& status) {
  const double dt = k.dt;
  const dlanes zero = splat(0.0);
  const size_t ne = b.size();
  const foam_lanes::Batch<kFull> bt(b, a, dt, e0, count);
  const auto& x = bt.x;
  const auto& v = bt.v;
  auto load = [&](const double* p) { return bt.load(p); };
  double* const hist = b.history.data();
  auto history = [&](int slot) { return load(hist + slot * ne); };

  // Centre gradients and volume at t(n) (hex_shape::centre_gradients).
  dlanes jc[3][3], jci[3][3], bn[3][8];
  centre_jacobian(x[0], x[1], x[2], jc);
  const dlanes det = invert3(jc, jci);
  const dlanes vn = 8.0 * det;
  for (int n = 0; n < 8; ++n) {
    const double nx = 0.125 * kXi[n], ny = 0.125 * kEta[n], nz = 0.125 * kZeta[n];
    for (int i = 0; i < 3; ++i) bn[i][n] = jci[0][i] * nx + jci[1][i] * ny + jci[2][i] * nz;
  }
  // The lanes the scalar kernel computes: its own elements, alive, with a positive volume.
  bool ok[W];
  mlanes active{};
  for (int l = 0; l < W; ++l) {
    ok[l] = (kFull || l < count) && b.alive[bt.el[l]] && vn[l] > 0;
    active[l] = ok[l] ? -1 : 0;
  }

  // Rate of deformation at mid-step (foam_kernel::centre_rate_of_deformation).
  dlanes d[3][3];
  const dlanes vm = foam_lanes::centre_rate_of_deformation(bt.xm, v, vn, d);

  // F = J J0^-1, B = F F^T, its principal basis from last cycle's.
  dlanes j0i[3][3], f[3][3], bl[3][3], nv[3][3], ar[3][3];
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      j0i[i][c] = history(15 + 3 * i + c);
      nv[i][c] = history(6 + 3 * i + c);
    }
  mat_mul3(jc, j0i, f);
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c)
      bl[i][c] = f[i][0] * f[c][0] + f[i][1] * f[c][1] + f[i][2] * f[c][2];
  eigen3_from(bl, nv, ar, active);

  // The law per principal direction: the new stress sp, the hysteresis state (sh, eps) to
  // store, the tangent for the step and the hourglass modulus.
  const dlanes J = vn / load(b.volume0.data());
  dlanes sp[3], sh[3], eps[3], tangent = zero, hg_modulus = zero;
  for (int i = 0; i < 3; ++i) {
    sh[i] = history(2 * i);
    eps[i] = history(2 * i + 1);
  }
  law_lanes(k.law, ar, J, sp, sh, eps, tangent, hg_modulus);
  dlanes s[6];
  const int ii[6] = {0, 1, 2, 0, 1, 2}, jj[6] = {0, 1, 2, 1, 2, 0};
  for (int c = 0; c < 6; ++c) {
    dlanes acc = zero;
    for (int m = 0; m < 3; ++m) acc += sp[m] * nv[ii[c]][m] * nv[jj[c]][m];
    s[c] = acc + k.eta * d[ii[c]][jj[c]];
  }

  // Stable step and bulk viscosity (foam_kernel::step_and_viscosity).
  const dlanes rho = k.rho0 / J;
  const dlanes trd = d[0][0] + d[1][1] + d[2][2];
  const auto [dt_stable, q, c_wave] = foam_lanes::step_and_viscosity(
      bn, history(kFoamLengthSlot), tangent, k.rho0, rho, trd, a.q1, a.q2, k.eta);
  dlanes d_internal;
  {
    const dlanes dv[6] = {d[0][0], d[1][1], d[2][2], d[0][1], d[1][2], d[2][0]};
    dlanes work = zero;
    for (int cc = 0; cc < 3; ++cc) work += 0.5 * (load(b.stress[cc].data()) + s[cc]) * dv[cc];
    for (int cc = 3; cc < 6; ++cc) work += (load(b.stress[cc].data()) + s[cc]) * dv[cc];
    work -= 0.5 * (load(b.bulk_q.data()) + q) * trd;
    d_internal = work * vm * dt;
  }

  // Nodal forces V (sigma - q I) b_I.
  dlanes fe[3][8];
  {
    const dlanes sxx = s[0] - q, syy = s[1] - q, szz = s[2] - q;
    for (int n = 0; n < 8; ++n) {
      const dlanes bx = bn[0][n], by = bn[1][n], bz = bn[2][n];
      fe[0][n] = vn * (sxx * bx + s[3] * by + s[5] * bz);
      fe[1][n] = vn * (s[3] * bx + syy * by + s[4] * bz);
      fe[2][n] = vn * (s[5] * bx + s[4] * by + szz * bz);
    }
  }

  // Flanagan-Belytschko hourglass control, as the scalar kernel.
  dlanes d_hourglass = zero, hg_power = zero, st[4][3], k_new = zero;
  if (k.qh > 0) {
    dlanes g[4][8], qd[4][3];
    for (int m = 0; m < 4; ++m) {
      dlanes hx = zero, hy = zero, hz = zero;
      for (int n = 0; n < 8; ++n) {
        hx += kGamma[m][n] * x[0][n];
        hy += kGamma[m][n] * x[1][n];
        hz += kGamma[m][n] * x[2][n];
      }
      for (int n = 0; n < 8; ++n)
        g[m][n] = kGamma[m][n] - (hx * bn[0][n] + hy * bn[1][n] + hz * bn[2][n]);
      for (int i = 0; i < 3; ++i) {
        qd[m][i] = zero;
        for (int n = 0; n < 8; ++n) qd[m][i] += v[i][n] * g[m][n];
      }
    }
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) st[m][i] = load(b.hg_force.data() + (3 * m + i) * ne);
    dlanes hg[4][3];
    if (k.stiff_hg) {
      dlanes bb = zero;
      for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) bb += bn[i][n] * bn[i][n];
      k_new = k.qh * hg_modulus * vn * bb / 24.0;
      const dlanes k_prev = history(kFoamHistory - 1);
      const mlanes falls = k_new < k_prev;
      const dlanes ratio = k_new / k_prev;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) st[m][i] = falls ? st[m][i] * ratio : st[m][i];
      dlanes w = zero;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) {
          const dlanes inc = k_new * dt * qd[m][i];
          hg[m][i] = st[m][i] + inc;
          w += (st[m][i] + 0.5 * inc) * qd[m][i] * dt;
          st[m][i] = hg[m][i];
        }
      d_hourglass = w;
    } else {
      dlanes p_after = zero;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) p_after += st[m][i] * qd[m][i];
      d_hourglass = 0.25 * (a.dt_prev2 + dt) * (load(b.hg_power.data()) + p_after);
      dlanes cb = zero;
      const dlanes v2 = vn * vn;
      for (int l = 0; l < W; ++l) cb[l] = std::cbrt(v2[l]);
      const dlanes cv = 0.25 * k.qh * rho * c_wave * cb;
      dlanes p_before = zero;
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) {
          hg[m][i] = cv * qd[m][i];
          st[m][i] = hg[m][i];
          p_before += hg[m][i] * qd[m][i];
        }
      hg_power = p_before;
    }
    for (int n = 0; n < 8; ++n)
      for (int i = 0; i < 3; ++i) {
        dlanes fsum = zero;
        for (int m = 0; m < 4; ++m) fsum += hg[m][i] * g[m][n];
        fe[i][n] += fsum;
      }
  }

  // Stores: the lanes the scalar kernel computes get its state, with one vector store per
  // array where that is every lane; the dead and inverted ones its other cases.
  bool all_ok = kFull;
  for (int l = 0; l < W; ++l) all_ok = all_ok && ok[l];
  auto store = [&](double* p, dlanes val) { foam_lanes::store_lanes(bt, ok, all_ok, p, val); };
  for (int i = 0; i < 3; ++i) {
    store(hist + 2 * i * ne, sh[i]);
    store(hist + (2 * i + 1) * ne, eps[i]);
    for (int c = 0; c < 3; ++c) store(hist + (6 + 3 * i + c) * ne, nv[i][c]);
  }
  store(b.dt_stable.data(), dt_stable);
  store(b.d_internal.data(), d_internal);
  store(b.bulk_q.data(), q);
  store(b.volume.data(), vn);
  for (int cc = 0; cc < 6; ++cc) store(b.stress[cc].data(), s[cc]);
  if (k.qh > 0) {
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) store(b.hg_force.data() + (3 * m + i) * ne, st[m][i]);
    if (k.stiff_hg)
      store(hist + (kFoamHistory - 1) * ne, k_new);
    else
      store(b.hg_power.data(), hg_power);
  }
  store(b.d_hourglass.data(), d_hourglass);
  if constexpr (kFull)
    lanes::prefetch_lines<1>(force + 24 * (b.offset + std::min(e0 + 2 * W, ne - W)), 24 * W);
  foam_lanes::write_forces(b, bt, ok, fe, force, status);
}

}  // namespace

HexKernelStatus foam_hex_forces(HexBlock& b, const HexMaterial& hm, const HexKernelArgs& a,
                                size_t begin, size_t end, double* force) {
  if (b.full_integration) return foam_full_hex_forces(b, hm, a, begin, end, force);
  HexKernelStatus status;
  const Material& mat = *hm.mat;
  const FoamConsts k{FoamLaw(mat, mat.foam_loading_curve >= 0 ? hm.foam_loading : nullptr,
                             mat.foam_unloading_curve >= 0 ? hm.foam_unloading : nullptr),
                     mat.density,
                     mat.foam_damping,
                     a.dt_prev,
                     b.hourglass.form == HourglassForm::stiffness,
                     b.hourglass.coefficient};
  size_t e = begin;
  for (; e + W <= end; e += W) foam_batch<true>(b, k, a, e, W, force, status);
  if (e < end) foam_batch<false>(b, k, a, e, static_cast<int>(end - e), force, status);
  return status;
}

}  // namespace legsim
