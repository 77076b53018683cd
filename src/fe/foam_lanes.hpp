#pragma once
// Lane forms of the foam kernels' shared steps (fe/foam.cpp), used by the batch kernels of
// fe/foam_batch.cpp (one-point) and fe/foam_full_batch.cpp (fully integrated): each lane does the
// scalar operations in the same order, so its results are the scalar kernel's to the bit.
#include <algorithm>
#include <cstring>

#include "core/curve.hpp"
#include "fe/foam.hpp"
#include "fe/hex8.hpp"
#include "fe/hex_shape.hpp"
#include "fe/lanes.hpp"

namespace legsim::foam_lanes {

using lanes::dlanes;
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
inline void jacobi_sweeps(dlanes (&a)[3][3], dlanes (&v)[3][3], double tol2, mlanes active) {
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

// symmetric_eigen3_from (fe/foam.cpp) on the lanes in `active`: B rotated into last cycle's
// basis v, symmetrised, and finished with Jacobi sweeps; ar receives the rotated matrix, whose
// diagonal holds the eigenvalues in the order of v's columns.
inline void eigen3_from(const dlanes (&bl)[3][3], dlanes (&v)[3][3], dlanes (&ar)[3][3],
                        mlanes active) {
  dlanes av[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      av[i][j] = bl[i][0] * v[0][j] + bl[i][1] * v[1][j] + bl[i][2] * v[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      ar[i][j] = v[0][i] * av[0][j] + v[1][i] * av[1][j] + v[2][i] * av[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) ar[i][j] = ar[j][i] = 0.5 * (ar[i][j] + ar[j][i]);
  jacobi_sweeps(ar, v, 1e-16, active);
}

// A piecewise-linear curve's segment at t on every lane: the segment Curve::eval_extrapolated
// and Curve::slope (core/curve.cpp) take, i with x[i] <= t < x[i+1] clamped to the end
// segments, found by counting the inner abscissae at or below t.
struct CurveSegment {
  dlanes x0, x1, y0, y1;
};
inline CurveSegment curve_segment(const Curve& c, dlanes t) {
  const size_t n = c.x.size();
  size_t i0[W] = {}, i1[W];
  for (size_t k = 1; k + 1 < n; ++k) {
    const mlanes at_or_below = splat(c.x[k]) <= t;
    for (int l = 0; l < W; ++l) i0[l] += at_or_below[l] != 0;
  }
  for (int l = 0; l < W; ++l) i1[l] = i0[l] + 1;
  return {lanes::gather(c.x.data(), i0), lanes::gather(c.x.data(), i1),
          lanes::gather(c.y.data(), i0), lanes::gather(c.y.data(), i1)};
}
// Curve::interpolate and Curve::slope on a segment (curves of at least two points).
inline dlanes curve_value(const CurveSegment& s, dlanes t) {
  const dlanes w = (t - s.x0) / (s.x1 - s.x0);
  return lanes::vfma(w, s.y1 - s.y0, s.y0);
}
inline dlanes curve_slope(const CurveSegment& s) {
  return (s.y1 - s.y0) / (s.x1 - s.x0);
}

// Curve::eval_extrapolated and Curve::slope at t on every lane, for any curve that validates:
// a one-point curve is the constant y0 with slope 0, as the scalar curve makes it.
struct CurvePoint {
  dlanes value, slope;
};
inline CurvePoint curve_at(const Curve& c, dlanes t) {
  if (c.x.size() < 2) return {splat(c.y.front()), splat(0.0)};
  const CurveSegment s = curve_segment(c, t);
  return {curve_value(s, t), curve_slope(s)};
}

// FoamLaw::update and FoamLaw::hourglass_modulus on every lane, for the three principal
// directions in order: the scalar law's operations, each std::max, min and clamp written out as
// the comparison the standard library makes, so its bits. Gives the Cauchy stress sp (tension
// positive) and updates the hysteresis state (sh, eps), the tangent and the hourglass modulus.
inline void law_lanes(const FoamLaw& law, const dlanes (&ar)[3][3], dlanes J, dlanes (&sp)[3],
                      dlanes (&sh)[3], dlanes (&eps)[3], dlanes& tangent, dlanes& hg_modulus) {
  const dlanes zero = splat(0.0);
  const double E = law.tension_modulus, slope = law.slope, ec = law.ec;
  const dlanes hg_tension = splat(E), hg_linear = splat(std::max(law.k_load, E));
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
    dlanes hi, hg_compression;
    if (law.loading) {
      const CurvePoint load = curve_at(*law.loading, e);
      hi = load.value;
      hg_compression = load.slope < E ? splat(E) : load.slope;
    } else {
      hi = law.k_load * e;
      hg_compression = hg_linear;
    }
    const dlanes fu = law.unloading      ? curve_at(*law.unloading, e).value
                      : law.k_unload > 0 ? law.k_unload * e
                                         : law.unload_scale * hi;
    const dlanes lo = hi < fu ? hi : fu;
    const dlanes v = sh[i] + slope * (e - eps[i]);
    const dlanes s_cmp = v < lo ? lo : (hi < v ? hi : v);
    const dlanes em = 0.999999 < e ? splat(0.999999) : e;
    const dlanes r = (1 - ec) / (1 - em);
    const mlanes locked = e > ec;
    const dlanes lt = locked ? slope * r * r : zero;
    const dlanes lock = locked ? slope * (1 - ec) * (r - 1) : zero;
    // std::max(tangent, std::max(slope, E) + lockup_tangent(e)), as FoamLaw::update.
    const dlanes t_sum = (slope < E ? E : slope) + lt;
    const dlanes t_cmp = tangent < t_sum ? t_sum : tangent;
    const dlanes pc = tension ? s_ten : s_cmp + lock;
    sh[i] = tension ? s_ten : s_cmp;
    eps[i] = e;
    tangent = tension ? t_ten : t_cmp;
    const dlanes hgm = tension ? hg_tension : hg_compression;
    hg_modulus = hg_modulus < hgm ? hgm : hg_modulus;
    sp[i] = -pc * lam / J;
  }
}

struct StepAndViscosity {
  dlanes dt_stable, q, c_wave;
};

// foam_kernel::step_and_viscosity on every lane.
inline StepAndViscosity step_and_viscosity(const dlanes (&bn)[3][8], dlanes lc0, dlanes tangent,
                                           double rho0, dlanes rho, dlanes trd, double q1,
                                           double q2, double eta) {
  const dlanes zero = splat(0.0);
  const dlanes c = vsqrt(tangent / rho0);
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
  const dlanes c_wave = lc0 > zero ? c * lc / lc0 : c;
  const mlanes comp = trd < zero;
  StepAndViscosity out;
  out.c_wave = c_wave;
  out.q = comp ? rho * lc * (q1 * lc * trd * trd - q2 * c_wave * trd) : zero;
  const dlanes qv = comp ? q1 * lc * -trd + q2 * c_wave : zero;
  out.dt_stable = lc / (qv + vsqrt(qv * qv + c_wave * c_wave));
  if (eta > 0) {
    const dlanes diff = lc * lc * rho / (2.0 * eta);
    out.dt_stable = diff < out.dt_stable ? diff : out.dt_stable;
  }
  return out;
}

// One batch of elements [e0, e0 + count) on the lanes, count <= W (count == W when kFull); spare
// lanes repeat e0 and store nothing. Per-element arrays are slot by slot (fe/hex8.hpp,
// fe/foam.hpp): a full batch's W values of a slot are contiguous. With some 50 such streams, more
// than the hardware prefetcher follows, each access also asks for the line of the batch four
// ahead (a third less time).
template <bool kFull>
struct Batch {
  size_t e0, ne, ahead;
  int count;
  size_t el[W];
  // The element's nodal positions at t(n), velocities at t(n-1/2) and mid-step positions.
  dlanes x[3][8], v[3][8], xm[3][8];

  Batch(const HexBlock& b, const HexKernelArgs& a, double dt, size_t first, int n_el)
      : e0(first), ne(b.size()), ahead(std::min(first + 4 * W, b.size() - 1)), count(n_el) {
    for (int l = 0; l < W; ++l) el[l] = e0 + (kFull || l < count ? l : 0);
    for (int n = 0; n < 8; ++n) {
      size_t q[W];
      for (int l = 0; l < W; ++l) q[l] = static_cast<size_t>(b.conn[8 * el[l] + n]);
      const double* px[3] = {a.x, a.y, a.z};
      const double* pv[3] = {a.vx, a.vy, a.vz};
      for (int i = 0; i < 3; ++i) {
        x[i][n] = lanes::gather(px[i], q);
        v[i][n] = lanes::gather(pv[i], q);
        xm[i][n] = x[i][n] - 0.5 * dt * v[i][n];
      }
    }
  }
  int used() const { return kFull ? W : count; }
  dlanes load(const double* p) const { return lanes::load_batch<kFull>(p, e0, el, ahead); }
};

// foam_kernel::centre_rate_of_deformation on every lane: the mid-step rate of deformation d at
// the centre and the mid-step volume, `fallback` (d = 0) where that configuration is degenerate.
inline dlanes centre_rate_of_deformation(const dlanes (&xm)[3][8], const dlanes (&v)[3][8],
                                         dlanes fallback, dlanes (&d)[3][3]) {
  const dlanes zero = splat(0.0);
  dlanes jm[3][3], jmi[3][3], jv[3][3], lg[3][3];
  hex_shape::centre_jacobian(xm[0], xm[1], xm[2], jm);
  const dlanes detm = hex_shape::invert3(jm, jmi);
  hex_shape::centre_jacobian(v[0], v[1], v[2], jv);
  hex_shape::mat_mul3(jv, jmi, lg);
  const mlanes m_ok = detm > zero;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) d[i][c] = m_ok ? 0.5 * (lg[i][c] + lg[c][i]) : zero;
  return m_ok ? 8.0 * detm : fallback;
}

// The scalar kernels' per-element ends on the batch's lanes: a dead element gets no force, no
// energy and no step limit; one the kernel could not compute (ok false: inverted) no force and a
// zero step, and is reported; the others their nodal forces fe.
template <bool kFull>
void write_forces(HexBlock& b, const Batch<kFull>& bt, const bool (&ok)[W],
                  const dlanes (&fe)[3][8], double* force, HexKernelStatus& status) {
  for (int l = 0; l < bt.used(); ++l) {
    const size_t e = bt.el[l];
    double* out = force + 24 * (b.offset + e);
    if (!b.alive[e]) {
      std::fill(out, out + 24, 0.0);
      b.d_internal[e] = b.d_hourglass[e] = 0.0;
      b.dt_stable[e] = 1e30;
      continue;
    }
    if (!ok[l]) {
      if (status.inverted < 0) status.inverted = static_cast<int64_t>(e);
      std::fill(out, out + 24, 0.0);
      b.dt_stable[e] = 0;
      continue;
    }
    for (int n = 0; n < 8; ++n)
      for (int i = 0; i < 3; ++i) out[3 * n + i] = fe[i][n][l];
  }
}

// Stores a lane value into a per-element array for the lanes in ok: one vector store where that
// is every lane of a full batch.
template <bool kFull>
void store_lanes(const Batch<kFull>& bt, const bool (&ok)[W], bool all_ok, double* p, dlanes v) {
  if constexpr (kFull) __builtin_prefetch(p + bt.ahead, 1);
  if (all_ok)
    std::memcpy(p + bt.e0, &v, sizeof v);
  else
    for (int l = 0; l < bt.used(); ++l)
      if (ok[l]) p[bt.el[l]] = v[l];
}

}  // namespace legsim::foam_lanes
