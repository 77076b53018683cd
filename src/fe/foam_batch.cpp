// The one-point foam kernel W elements at a time (fe/lanes.hpp). Every lane does the operations
// of foam_hex_forces_scalar (fe/foam.cpp) in the same order, so its results are that kernel's to
// the bit (tests/shell/test_foam_batch.cpp checks it); only the loops over elements moved into
// the vector lanes. Two parts stay lane by lane: the one-dimensional law (curve look-ups) and
// the cube root of the viscous hourglass form (libm's, as the scalar kernel). The Jacobi sweeps
// of the eigen-decomposition run while any lane has not converged; a converged lane, or one
// whose rotation the scalar kernel skips, keeps its values by selection.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "fe/foam.hpp"
#include "fe/foam_kernel.hpp"
#include "fe/hex_shape.hpp"
#include "fe/lanes.hpp"

namespace legsim {

namespace {

using hex_shape::centre_jacobian;
using hex_shape::invert3;
using hex_shape::kEta;
using hex_shape::kGamma;
using hex_shape::kXi;
using hex_shape::kZeta;
using hex_shape::mat_mul3;
using lanes::dlanes;
using lanes::gather;
using lanes::splat;
using lanes::vabs;
using lanes::vsqrt;
using lanes::W;
using mlanes = decltype(dlanes{} < dlanes{});  // lane masks: all bits set where true

inline bool any(mlanes m) {
  bool r = false;
  for (int l = 0; l < W; ++l) r |= m[l] != 0;
  return r;
}

// The Jacobi sweeps of fe/foam.cpp on the lanes in `active`.
void jacobi_sweeps(dlanes (&a)[3][3], dlanes (&v)[3][3], double tol2, mlanes active) {
  const dlanes zero = splat(0.0), one = splat(1.0);
  for (int sweep = 0; sweep < 50; ++sweep) {
    const dlanes off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const dlanes diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    active &= ~(off <= tol2 * diag);
    if (!any(active)) return;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        const mlanes rot = active & (a[p][q] != zero);
        if (!any(rot)) continue;
        const dlanes theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const dlanes t = (theta >= zero ? one : -one) / (vabs(theta) + vsqrt(theta * theta + 1.0));
        const dlanes c = 1.0 / vsqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const dlanes akp = a[k][p], akq = a[k][q];
          a[k][p] = rot ? c * akp - s * akq : akp;
          a[k][q] = rot ? s * akp + c * akq : akq;
        }
        for (int k = 0; k < 3; ++k) {
          const dlanes apk = a[p][k], aqk = a[q][k];
          a[p][k] = rot ? c * apk - s * aqk : apk;
          a[q][k] = rot ? s * apk + c * aqk : aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const dlanes vkp = v[k][p], vkq = v[k][q];
          v[k][p] = rot ? c * vkp - s * vkq : vkp;
          v[k][q] = rot ? s * vkp + c * vkq : vkq;
        }
      }
  }
}

// FoamLaw::update and FoamLaw::hourglass_modulus of a law without curves on every lane, for
// the three principal directions in order: the scalar law's operations, each std::max, min and
// clamp written out as the comparison the standard library makes, so its bits. Gives the
// Cauchy stress sp (tension positive) and updates the hysteresis state (sh, eps), the tangent
// and the hourglass modulus.
void linear_law(const FoamLaw& law, const dlanes (&ar)[3][3], dlanes J, dlanes (&sp)[3],
                dlanes (&sh)[3], dlanes (&eps)[3], dlanes& tangent, dlanes& hg_modulus) {
  const dlanes zero = splat(0.0);
  const double E = law.tension_modulus, slope = law.slope, ec = law.ec;
  const dlanes hg_tension = splat(E), hg_compression = splat(std::max(law.k_load, E));
  for (int i = 0; i < 3; ++i) {
    const dlanes a2 = ar[i][i];
    const dlanes lam = vsqrt(a2 < zero ? zero : a2);
    const dlanes e = 1.0 - lam;
    const mlanes tension = e <= zero;
    // Tension: linear to the cut-off.
    const dlanes te = E * e;
    const dlanes s_ten = te < -law.tension_cutoff ? splat(-law.tension_cutoff) : te;
    const dlanes t_ten = tangent < E ? splat(E) : tangent;
    // Compression: the hysteresis slope between the unloading and loading lines, and lock-up.
    const dlanes hi = law.k_load * e;
    const dlanes fu = law.k_unload > 0 ? law.k_unload * e : law.unload_scale * hi;
    const dlanes lo = hi < fu ? hi : fu;
    const dlanes v = sh[i] + slope * (e - eps[i]);
    const dlanes s_cmp = v < lo ? lo : (hi < v ? hi : v);
    const dlanes em = 0.999999 < e ? splat(0.999999) : e;
    const dlanes r = (1 - ec) / (1 - em);
    const mlanes locked = e > ec;
    const dlanes lt = locked ? slope * r * r : zero;
    const dlanes lock = locked ? slope * (1 - ec) * (r - 1) : zero;
    dlanes t_cmp = tangent < slope ? splat(slope) : tangent;
    t_cmp = t_cmp < E ? splat(E) : t_cmp;
    t_cmp = t_cmp < lt ? lt : t_cmp;
    const dlanes pc = tension ? s_ten : s_cmp + lock;
    sh[i] = tension ? s_ten : s_cmp;
    eps[i] = e;
    tangent = tension ? t_ten : t_cmp;
    const dlanes hgm = tension ? hg_tension : hg_compression;
    hg_modulus = hg_modulus < hgm ? hgm : hg_modulus;
    sp[i] = -pc * lam / J;
  }
}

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
  size_t el[W];
  for (int l = 0; l < W; ++l) el[l] = e0 + (kFull || l < count ? l : 0);
  // Per-element arrays are slot by slot (fe/hex8.hpp, fe/foam.hpp): a full batch's W values
  // of a slot are contiguous. With some 50 such streams, more than the hardware prefetcher
  // follows, each access also asks for the line of the batch four ahead (a third less time).
  const size_t ahead = std::min(e0 + 4 * W, ne - 1);
  auto load = [&](const double* p) { return lanes::load_batch<kFull>(p, e0, el, ahead); };
  double* const hist = b.history.data();
  auto history = [&](int slot) { return load(hist + slot * ne); };

  // Nodal positions at t(n), velocities at t(n-1/2), mid-step positions.
  dlanes x[3][8], v[3][8], xm[3][8];
  for (int n = 0; n < 8; ++n) {
    size_t q[W];
    for (int l = 0; l < W; ++l) q[l] = static_cast<size_t>(b.conn[8 * el[l] + n]);
    const double* px[3] = {a.x, a.y, a.z};
    const double* pv[3] = {a.vx, a.vy, a.vz};
    for (int i = 0; i < 3; ++i) {
      x[i][n] = gather(px[i], q);
      v[i][n] = gather(pv[i], q);
      xm[i][n] = x[i][n] - 0.5 * dt * v[i][n];
    }
  }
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
    ok[l] = (kFull || l < count) && b.alive[el[l]] && vn[l] > 0;
    active[l] = ok[l] ? -1 : 0;
  }

  // Rate of deformation at mid-step (foam_kernel::centre_rate_of_deformation).
  dlanes d[3][3], vm;
  {
    dlanes jm[3][3], jmi[3][3], jv[3][3], lg[3][3];
    centre_jacobian(xm[0], xm[1], xm[2], jm);
    const dlanes detm = invert3(jm, jmi);
    centre_jacobian(v[0], v[1], v[2], jv);
    mat_mul3(jv, jmi, lg);
    const mlanes m_ok = detm > zero;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c) d[i][c] = m_ok ? 0.5 * (lg[i][c] + lg[c][i]) : zero;
    vm = m_ok ? 8.0 * detm : vn;
  }

  // F = J J0^-1, B = F F^T, its principal basis from last cycle's.
  dlanes j0i[3][3], f[3][3], bl[3][3], nv[3][3], av[3][3], ar[3][3];
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) {
      j0i[i][c] = history(15 + 3 * i + c);
      nv[i][c] = history(6 + 3 * i + c);
    }
  mat_mul3(jc, j0i, f);
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c)
      bl[i][c] = f[i][0] * f[c][0] + f[i][1] * f[c][1] + f[i][2] * f[c][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      av[i][j] = bl[i][0] * nv[0][j] + bl[i][1] * nv[1][j] + bl[i][2] * nv[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      ar[i][j] = nv[0][i] * av[0][j] + nv[1][i] * av[1][j] + nv[2][i] * av[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) ar[i][j] = ar[j][i] = 0.5 * (ar[i][j] + ar[j][i]);
  jacobi_sweeps(ar, nv, 1e-16, active);

  // The law per principal direction: the new stress sp, the hysteresis state (sh, eps) to
  // store, the tangent for the step and the hourglass modulus.
  const dlanes J = vn / load(b.volume0.data());
  dlanes sp[3], sh[3], eps[3], tangent = zero, hg_modulus = zero;
  for (int i = 0; i < 3; ++i) {
    sh[i] = history(2 * i);
    eps[i] = history(2 * i + 1);
  }
  if (!k.law.loading && !k.law.unloading)
    linear_law(k.law, ar, J, sp, sh, eps, tangent, hg_modulus);
  else
    for (int l = 0; l < W; ++l) {  // curve look-ups: lane by lane
      double tg = 0, hm = 0;
      for (int i = 0; i < 3; ++i) {
        sp[i][l] = 0;
        if (!ok[l]) continue;
        const double lam = std::sqrt(std::max(ar[i][i][l], 0.0));
        const double e = 1.0 - lam;
        double s_hyst = sh[i][l];
        const double pc = k.law.update(s_hyst, eps[i][l], e, tg);
        hm = std::max(hm, k.law.hourglass_modulus(e));
        sh[i][l] = s_hyst;
        eps[i][l] = e;
        sp[i][l] = -pc * lam / J[l];
      }
      tangent[l] = tg;
      hg_modulus[l] = hm;
    }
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
  const dlanes c = vsqrt(tangent / k.rho0);
  dlanes q, dt_stable;
  {
    dlanes g00 = zero, g11 = zero, g22 = zero, g01 = zero, g12 = zero, g02 = zero;
    for (int n = 0; n < 8; ++n) {
      g00 += bn[0][n] * bn[0][n];
      g11 += bn[1][n] * bn[1][n];
      g22 += bn[2][n] * bn[2][n];
      g01 += bn[0][n] * bn[1][n];
      g12 += bn[1][n] * bn[2][n];
      g02 += bn[0][n] * bn[2][n];
    }
    const dlanes r0 = g00 + vabs(g01) + vabs(g02), r1 = g11 + vabs(g01) + vabs(g12),
                 r2 = g22 + vabs(g02) + vabs(g12);
    // std::max({r0, r1, r2}): the first of the largest.
    dlanes gmax = r0;
    gmax = gmax < r1 ? r1 : gmax;
    gmax = gmax < r2 ? r2 : gmax;
    const dlanes lc = 1.0 / vsqrt(2.0 * gmax);
    const dlanes lc0 = history(kFoamLengthSlot);
    const dlanes c_wave = lc0 > zero ? c * lc / lc0 : c;
    const mlanes comp = trd < zero;
    q = comp ? rho * lc * (a.q1 * lc * trd * trd - a.q2 * c * trd) : zero;
    const dlanes qv = comp ? a.q1 * lc * -trd + a.q2 * c : zero;
    dt_stable = lc / (qv + vsqrt(qv * qv + c_wave * c_wave));
    if (k.eta > 0) {
      const dlanes diff = lc * lc * rho / (2.0 * k.eta);
      dt_stable = diff < dt_stable ? diff : dt_stable;
    }
  }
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
      const dlanes cv = 0.25 * k.qh * rho * c * cb;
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
  const int lanes_used = kFull ? W : count;
  bool all_ok = kFull;
  for (int l = 0; l < W; ++l) all_ok = all_ok && ok[l];
  auto store = [&](double* p, dlanes v) {
    if constexpr (kFull) __builtin_prefetch(p + ahead, 1);
    if (all_ok)
      std::memcpy(p + e0, &v, sizeof v);
    else
      for (int l = 0; l < lanes_used; ++l)
        if (ok[l]) p[el[l]] = v[l];
  };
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
  for (int l = 0; l < lanes_used; ++l) {
    const size_t e = el[l];
    double* out = force + 24 * (b.offset + e);
    if (!b.alive[e]) {
      std::fill(out, out + 24, 0.0);
      b.d_internal[e] = b.d_hourglass[e] = 0.0;
      b.dt_stable[e] = 1e30;
      continue;
    }
    if (!(vn[l] > 0)) {
      if (status.inverted < 0) status.inverted = static_cast<int64_t>(e);
      std::fill(out, out + 24, 0.0);
      b.dt_stable[e] = 0;
      continue;
    }
    for (int n = 0; n < 8; ++n)
      for (int i = 0; i < 3; ++i) out[3 * n + i] = fe[i][n][l];
  }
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
