// The fully integrated foam kernel W elements at a time (fe/lanes.hpp). Every lane does the
// operations of foam_full_hex_forces_scalar (fe/foam_full.cpp) in the same order, so its results
// are that kernel's to the bit (tests/shell/test_foam_batch.cpp checks it); only the loop over
// elements moved into the vector lanes, and the eight Gauss points stay a loop inside each lane.
#include <algorithm>
#include <cmath>
#include <cstring>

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
using hex_shape::jacobian;
using hex_shape::kEta;
using hex_shape::kXi;
using hex_shape::kZeta;
using hex_shape::mat_mul3;
using lanes::dlanes;
using lanes::splat;
using lanes::W;

struct FullConsts {
  FoamLaw law;
  double rho0, eta, dt;
};

// Elements [e0, e0 + count), count <= W (count == W when kFull); spare lanes repeat e0 and
// store nothing.
template <bool kFull>
void full_batch(HexBlock& b, const FullConsts& k, const HexKernelArgs& a, size_t e0, int count,
                double* force, HexKernelStatus& status) {
  const double dt = k.dt;
  const dlanes zero = splat(0.0);
  const size_t ne = b.size();
  const foam_lanes::Batch<kFull> bt(b, a, dt, e0, count);
  const auto& x = bt.x;
  const auto& v = bt.v;
  const auto& xm = bt.xm;
  auto load = [&](const double* p) { return bt.load(p); };
  double* const hist = b.history.data();
  auto history = [&](size_t slot) { return load(hist + slot * ne); };
  const auto& gd = hex_shape::gauss_derivatives();

  // Centre gradients and volume (hex_shape::centre_gradients).
  dlanes bn[3][8];
  dlanes vc;
  {
    dlanes j[3][3], ji[3][3];
    centre_jacobian(x[0], x[1], x[2], j);
    vc = 8.0 * invert3(j, ji);
    for (int n = 0; n < 8; ++n) {
      const double nx = 0.125 * kXi[n], ny = 0.125 * kEta[n], nz = 0.125 * kZeta[n];
      for (int i = 0; i < 3; ++i) bn[i][n] = ji[0][i] * nx + ji[1][i] * ny + ji[2][i] * nz;
    }
  }
  // The points' geometry; a lane inverted at the centre or any point computes nothing more.
  dlanes jc[8][3][3], bg[8][3][8], detg[8];
  mlanes good = vc > zero;
  for (int g = 0; g < 8; ++g) {
    dlanes jci[3][3];
    jacobian(x[0], x[1], x[2], gd[g], jc[g]);
    detg[g] = invert3(jc[g], jci);
    good &= detg[g] > zero;
    for (int n = 0; n < 8; ++n)
      for (int i = 0; i < 3; ++i)
        bg[g][i][n] = gd[g][0][n] * jci[0][i] + gd[g][1][n] * jci[1][i] + gd[g][2][n] * jci[2][i];
  }
  bool ok[W], all_ok = kFull;
  mlanes active{};
  for (int l = 0; l < W; ++l) {
    ok[l] = (kFull || l < count) && b.alive[bt.el[l]] && good[l] != 0;
    active[l] = ok[l] ? -1 : 0;
    all_ok = all_ok && ok[l];
  }
  auto store = [&](double* p, dlanes val) { foam_lanes::store_lanes(bt, ok, all_ok, p, val); };

  // The points' stresses; the bulk viscosity needs the largest tangent of all eight.
  const int ii[6] = {0, 1, 2, 0, 1, 2}, jj[6] = {0, 1, 2, 1, 2, 0};
  dlanes sg[8][6];
  dlanes tangent = zero, work = zero, vol = zero;
  for (int g = 0; g < 8; ++g) {
    auto slot = [&](int s) { return foam_full_slot(g, s); };
    dlanes d[3][3], vm;
    {
      dlanes jm[3][3], jmi[3][3], jv[3][3], lg[3][3];
      jacobian(xm[0], xm[1], xm[2], gd[g], jm);
      vm = invert3(jm, jmi);
      jacobian(v[0], v[1], v[2], gd[g], jv);
      mat_mul3(jv, jmi, lg);
      const mlanes m_ok = vm > zero;
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 3; ++c) d[i][c] = m_ok ? 0.5 * (lg[i][c] + lg[c][i]) : zero;
      vm = m_ok ? vm : zero;
    }
    dlanes j0i[3][3], f[3][3], bl[3][3], nv[3][3], ar[3][3];
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) {
        j0i[i][c] = history(slot(15 + 3 * i + c));
        nv[i][c] = history(slot(6 + 3 * i + c));
      }
    mat_mul3(jc[g], j0i, f);
    const dlanes J = hex_shape::det3(f);
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c)
        bl[i][c] = f[i][0] * f[c][0] + f[i][1] * f[c][1] + f[i][2] * f[c][2];
    eigen3_from(bl, nv, ar, active);
    dlanes sp[3], sh[3], eps[3];
    for (int i = 0; i < 3; ++i) {
      sh[i] = history(slot(2 * i));
      eps[i] = history(slot(2 * i + 1));
    }
    dlanes unused = zero;  // the hourglass modulus: no hourglass control here
    law_lanes(k.law, ar, J, sp, sh, eps, tangent, unused);
    dlanes w = zero;
    for (int c = 0; c < 6; ++c) {
      dlanes acc = zero;
      for (int m = 0; m < 3; ++m) acc += sp[m] * nv[ii[c]][m] * nv[jj[c]][m];
      sg[g][c] = acc + k.eta * d[ii[c]][jj[c]];
      w += (c < 3 ? 0.5 : 1.0) * (history(slot(24 + c)) + sg[g][c]) * d[ii[c]][jj[c]];
      store(hist + slot(24 + c) * ne, sg[g][c]);
    }
    work += w * vm * dt;
    vol += detg[g];
    for (int i = 0; i < 3; ++i) {
      store(hist + slot(2 * i) * ne, sh[i]);
      store(hist + slot(2 * i + 1) * ne, eps[i]);
      for (int c = 0; c < 3; ++c) store(hist + slot(6 + 3 * i + c) * ne, nv[i][c]);
    }
  }

  // Stable step and bulk viscosity from the centre, as the one-point foam element.
  dlanes dc[3][3];
  const dlanes vmc = foam_lanes::centre_rate_of_deformation(xm, v, vc, dc);
  const dlanes trd = dc[0][0] + dc[1][1] + dc[2][2];
  const dlanes rho = k.rho0 * load(b.volume0.data()) / vol;
  const auto [dt_stable, q, c_wave] = foam_lanes::step_and_viscosity(
      bn, history(kFoamFullLengthSlot), tangent, k.rho0, rho, trd, a.q1, a.q2, k.eta);
  work -= 0.5 * (load(b.bulk_q.data()) + q) * trd * vmc * dt;

  // Nodal forces sum_g det J_g (sigma_g - q I) b_g, and the element's mean stress.
  dlanes fe[3][8], avg[6];
  for (int n = 0; n < 8; ++n)
    for (int i = 0; i < 3; ++i) fe[i][n] = zero;
  for (int c = 0; c < 6; ++c) avg[c] = zero;
  for (int g = 0; g < 8; ++g) {
    const dlanes* s = sg[g];
    const dlanes sxx = s[0] - q, syy = s[1] - q, szz = s[2] - q, wg = detg[g];
    for (int n = 0; n < 8; ++n) {
      const dlanes bx = bg[g][0][n], by = bg[g][1][n], bz = bg[g][2][n];
      fe[0][n] += wg * (sxx * bx + s[3] * by + s[5] * bz);
      fe[1][n] += wg * (s[3] * bx + syy * by + s[4] * bz);
      fe[2][n] += wg * (s[5] * bx + s[4] * by + szz * bz);
    }
    for (int c = 0; c < 6; ++c) avg[c] += 0.125 * s[c];
  }

  store(b.dt_stable.data(), dt_stable);
  store(b.d_internal.data(), work);
  store(b.bulk_q.data(), q);
  store(b.volume.data(), vol);
  for (int c = 0; c < 6; ++c) store(b.stress[c].data(), avg[c]);
  for (int l = 0; l < bt.used(); ++l) b.d_hourglass[bt.el[l]] = 0.0;  // no hourglass modes
  foam_lanes::write_forces(b, bt, ok, fe, force, status);
}

}  // namespace

HexKernelStatus foam_full_hex_forces(HexBlock& b, const HexMaterial& hm, const HexKernelArgs& a,
                                     size_t begin, size_t end, double* force) {
  HexKernelStatus status;
  const Material& mat = *hm.mat;
  const FullConsts k{FoamLaw(mat, mat.foam_loading_curve >= 0 ? hm.foam_loading : nullptr,
                             mat.foam_unloading_curve >= 0 ? hm.foam_unloading : nullptr),
                     mat.density, mat.foam_damping, a.dt_prev};
  size_t e = begin;
  for (; e + W <= end; e += W) full_batch<true>(b, k, a, e, W, force, status);
  if (e < end) full_batch<false>(b, k, a, e, static_cast<int>(end - e), force, status);
  return status;
}

}  // namespace legsim
