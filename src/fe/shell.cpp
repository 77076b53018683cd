#include "fe/shell.hpp"

#include "fe/lanes.hpp"

#include <algorithm>
#include <cmath>

namespace legsim {

void ShellBlock::resize_state() {
  const size_t n = size();
  thickness0.resize(n, 0.0);
  thickness.resize(n, 0.0);
  area0.resize(n, 0.0);
  const size_t padded = (n + kLanes - 1) / kLanes * kLanes;
  stress_lanes.assign(5 * nip * padded, 0.0);
  plastic_strain_lanes.assign(nip * padded, 0.0);
  hg_lanes.assign(5 * padded, 0.0);
  hg_power.assign(n, 0.0);
  dt_stable.assign(n, 1e30);
  d_internal.assign(n, 0.0);
  d_hourglass.assign(n, 0.0);
  hourglass_energy.assign(n, 0.0);
  mass_factor.assign(n, 1.0);
  alive.assign(n, 1);
  if (region.size() != n) region.assign(n, 0);
}

void ShellBlock::set_points(int n) {
  nip = std::clamp(n, 1, kShellMaxPoints);
  // Gauss-Legendre by Newton on P_n from the Chebyshev-like start (Abramowitz & Stegun 25.4.29).
  for (int i = 0; i < nip; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (nip + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= nip; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = nip * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    zeta[i] = x;
    weight[i] =
        1.0 / ((1 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2), halved: the weights sum to 1
  }
  if (nip == 1) {
    zeta[0] = 0;
    weight[0] = 1;
  }
}

ShellMaterial::ShellMaterial(const Material& m, const Curve* hardening)
    : mat(&m),
      law(m, hardening),
      plastic(m.kind == MaterialKind::j2_plastic),
      fail(m.failure_strain) {}

namespace {

// The geometry below is written once for T = double (set-up, stable step) and T = vd (kLanes
// elements of a batch, fe/shell_lanes.hpp).

// Co-rotational frame and local coordinates (relative to the centroid). Quads: e3 along the
// cross product of the diagonals (Belytschko-Tsay); triangles: of two sides. e1 along side 1-2.
template <int NN, class T>
[[gnu::always_inline]] inline void local_frame(const T p[4][3], T e[3][3], T xl[4], T yl[4],
                                               T zl[4]) {
  T c[3];
  for (int i = 0; i < 3; ++i) {
    T s = p[0][i];
    for (int n = 1; n < NN; ++n) s += p[n][i];
    c[i] = s * (1.0 / NN);
  }
  T d1[3], d2[3];
  for (int i = 0; i < 3; ++i) {
    if (NN == 4) {
      d1[i] = p[2][i] - p[0][i];
      d2[i] = p[3][i] - p[1][i];
    } else {
      d1[i] = p[1][i] - p[0][i];
      d2[i] = p[2][i] - p[0][i];
    }
  }
  T n3[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
             d1[0] * d2[1] - d1[1] * d2[0]};
  const T inv3 = 1.0 / vsqrt(n3[0] * n3[0] + n3[1] * n3[1] + n3[2] * n3[2]);
  for (T& v : n3) v *= inv3;
  T s12[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
  const T sn = s12[0] * n3[0] + s12[1] * n3[1] + s12[2] * n3[2];
  for (int i = 0; i < 3; ++i) s12[i] -= sn * n3[i];
  const T inv1 = 1.0 / vsqrt(s12[0] * s12[0] + s12[1] * s12[1] + s12[2] * s12[2]);
  for (int i = 0; i < 3; ++i) {
    e[0][i] = s12[i] * inv1;
    e[2][i] = n3[i];
  }
  e[1][0] = e[2][1] * e[0][2] - e[2][2] * e[0][1];
  e[1][1] = e[2][2] * e[0][0] - e[2][0] * e[0][2];
  e[1][2] = e[2][0] * e[0][1] - e[2][1] * e[0][0];
  for (int n = 0; n < NN; ++n) {
    const T r[3] = {p[n][0] - c[0], p[n][1] - c[1], p[n][2] - c[2]};
    xl[n] = e[0][0] * r[0] + e[0][1] * r[1] + e[0][2] * r[2];
    yl[n] = e[1][0] * r[0] + e[1][1] * r[1] + e[1][2] * r[2];
    zl[n] = e[2][0] * r[0] + e[2][1] * r[1] + e[2][2] * r[2];
  }
}

// In-plane shape-function gradients at the centre; returns the area.
template <int NN, class T>
[[gnu::always_inline]] inline T gradients(const T xl[4], const T yl[4], T b1[4], T b2[4]) {
  if (NN == 4) {
    const T a2 = (xl[2] - xl[0]) * (yl[3] - yl[1]) + (xl[1] - xl[3]) * (yl[2] - yl[0]);
    const T inv = 1.0 / a2;
    b1[0] = (yl[1] - yl[3]) * inv;
    b1[1] = (yl[2] - yl[0]) * inv;
    b1[2] = (yl[3] - yl[1]) * inv;
    b1[3] = (yl[0] - yl[2]) * inv;
    b2[0] = (xl[3] - xl[1]) * inv;
    b2[1] = (xl[0] - xl[2]) * inv;
    b2[2] = (xl[1] - xl[3]) * inv;
    b2[3] = (xl[2] - xl[0]) * inv;
    return 0.5 * a2;
  }
  const T a2 = (xl[1] - xl[0]) * (yl[2] - yl[0]) - (xl[2] - xl[0]) * (yl[1] - yl[0]);
  const T inv = 1.0 / a2;
  b1[0] = (yl[1] - yl[2]) * inv;
  b1[1] = (yl[2] - yl[0]) * inv;
  b1[2] = (yl[0] - yl[1]) * inv;
  b2[0] = (xl[2] - xl[1]) * inv;
  b2[1] = (xl[0] - xl[2]) * inv;
  b2[2] = (xl[1] - xl[0]) * inv;
  b1[3] = b2[3] = 0.0 * a2;
  return 0.5 * a2;
}

// Inverse of the symmetric "inertia" J = sum (|r|^2 I - r r^T) of the nodes about the centroid,
// for the rigid-body projection.
template <class T>
[[gnu::always_inline]] inline void inertia_inverse(const T xl[4], const T yl[4], const T zl[4],
                                                   T ji[3][3]) {
  T j00 = yl[0] * yl[0] + zl[0] * zl[0], j11 = xl[0] * xl[0] + zl[0] * zl[0],
    j22 = xl[0] * xl[0] + yl[0] * yl[0], j01 = -xl[0] * yl[0], j02 = -xl[0] * zl[0],
    j12 = -yl[0] * zl[0];
  for (int n = 1; n < 4; ++n) {
    j00 += yl[n] * yl[n] + zl[n] * zl[n];
    j11 += xl[n] * xl[n] + zl[n] * zl[n];
    j22 += xl[n] * xl[n] + yl[n] * yl[n];
    j01 -= xl[n] * yl[n];
    j02 -= xl[n] * zl[n];
    j12 -= yl[n] * zl[n];
  }
  const T c00 = j11 * j22 - j12 * j12, c01 = j02 * j12 - j01 * j22, c02 = j01 * j12 - j11 * j02;
  const T det = j00 * c00 + j01 * c01 + j02 * c02;
  const T inv = 1.0 / det;
  ji[0][0] = c00 * inv;
  ji[0][1] = ji[1][0] = c01 * inv;
  ji[0][2] = ji[2][0] = c02 * inv;
  ji[1][1] = (j00 * j22 - j02 * j02) * inv;
  ji[1][2] = ji[2][1] = (j01 * j02 - j00 * j12) * inv;
  ji[2][2] = (j00 * j11 - j01 * j01) * inv;
}

// Removes the rigid rotation that fits the nodal velocities (Belytschko & Leviathan 1994): for a
// warped element the nodes lie off the mid-plane and a rigid rotation would otherwise strain it.
template <class T>
[[gnu::always_inline]] inline void project_velocities(const T xl[4], const T yl[4], const T zl[4],
                                                      T v[4][3], T w[4][3]) {
  T ji[3][3];
  inertia_inverse(xl, yl, zl, ji);
  T h[3] = {yl[0] * v[0][2] - zl[0] * v[0][1], zl[0] * v[0][0] - xl[0] * v[0][2],
            xl[0] * v[0][1] - yl[0] * v[0][0]};
  for (int n = 1; n < 4; ++n) {
    h[0] += yl[n] * v[n][2] - zl[n] * v[n][1];
    h[1] += zl[n] * v[n][0] - xl[n] * v[n][2];
    h[2] += xl[n] * v[n][1] - yl[n] * v[n][0];
  }
  T om[3];
  for (int i = 0; i < 3; ++i) om[i] = ji[i][0] * h[0] + ji[i][1] * h[1] + ji[i][2] * h[2];
  for (int n = 0; n < 4; ++n) {
    v[n][0] -= om[1] * zl[n] - om[2] * yl[n];
    v[n][1] -= om[2] * xl[n] - om[0] * zl[n];
    v[n][2] -= om[0] * yl[n] - om[1] * xl[n];
    for (int i = 0; i < 3; ++i) w[n][i] -= om[i];
  }
}

// The transpose of the projection on the forces: removes the unbalanced moment about the centroid.
template <class T>
[[gnu::always_inline]] inline void project_forces(const T xl[4], const T yl[4], const T zl[4],
                                                  T f[4][3], const T m[4][3]) {
  T ji[3][3];
  inertia_inverse(xl, yl, zl, ji);
  T t[3] = {yl[0] * f[0][2] - zl[0] * f[0][1] + m[0][0],
            zl[0] * f[0][0] - xl[0] * f[0][2] + m[0][1],
            xl[0] * f[0][1] - yl[0] * f[0][0] + m[0][2]};
  for (int n = 1; n < 4; ++n) {
    t[0] += yl[n] * f[n][2] - zl[n] * f[n][1] + m[n][0];
    t[1] += zl[n] * f[n][0] - xl[n] * f[n][2] + m[n][1];
    t[2] += xl[n] * f[n][1] - yl[n] * f[n][0] + m[n][2];
  }
  T a[3];
  for (int i = 0; i < 3; ++i) a[i] = ji[i][0] * t[0] + ji[i][1] * t[1] + ji[i][2] * t[2];
  for (int n = 0; n < 4; ++n) {
    f[n][0] -= a[1] * zl[n] - a[2] * yl[n];
    f[n][1] -= a[2] * xl[n] - a[0] * zl[n];
    f[n][2] -= a[0] * yl[n] - a[1] * xl[n];
  }
}

template <class T>
inline T max_side(const T p[4][3], int nn) {
  T l2 = 0.0 * p[0][0];
  for (int n = 0; n < nn; ++n) {
    const int k = (n + 1) % nn;
    const T dx = p[k][0] - p[n][0], dy = p[k][1] - p[n][1], dz = p[k][2] - p[n][2];
    l2 = vmax(l2, dx * dx + dy * dy + dz * dz);
  }
  return vsqrt(l2);
}

// Characteristic length over the wave speed sqrt(E / ((1 - nu) rho)): for a square one-point
// element the dilatation mode has omega = 2 c / L exactly with L_s = A / (longest side); for the
// equilateral constant-strain triangle it needs L_s = 2A / (longest side) * sqrt(8/9).
template <class T>
inline T stable_step(T area, T lmax, bool tri, double c) {
  const double f = tri ? 2.0 * std::sqrt(8.0 / 9.0) / c : 1.0 / c;
  return area / lmax * f;
}

// What the kernel needs of a block and its material, once per call.
struct BlockConsts {
  double E, nu, G, c_wave, dt, dt_prev2, zfac, qh, fail;
  bool stiff_hg, rate;
  int nip;
  double zf[kShellMaxPoints], wk[kShellMaxPoints];  // half the Gauss abscissae; weights
  double wz[kShellMaxPoints];                       // wk zf
  double wsum, wzsum;                               // sums of wk and wz (1 and 0 to round-off)
};

constexpr double kHourglassVector[4] = {1, -1, 1, -1};

// The lanes of group g: elements e0 + l, those with l in [lo, hi) inside the call's range, `live`
// the alive ones among them. A full group (all kLanes in range) moves each field as one vector;
// a cut one (at the end of a block or of an unaligned range) lane by lane, touching only its own
// elements, with the spare lanes repeating its first element.
struct Group {
  size_t g, e0;
  int lo, hi;
  bool full;
  size_t idx[kLanes];
  vmask live;

  Group(const ShellBlock& b, size_t group, size_t begin, size_t end)
      : g(group), e0(group * kLanes) {
    lo = static_cast<int>(std::max(begin, e0) - e0);
    hi = static_cast<int>(std::min(end, e0 + kLanes) - e0);
    full = lo == 0 && hi == kLanes;
    for (int l = 0; l < kLanes; ++l) {
      const bool in = l >= lo && l < hi;
      idx[l] = e0 + (in ? l : lo);
      live[l] = in && b.alive[idx[l]] ? -1 : 0;
    }
  }
  // A per-element array.
  vd load(const double* arr) const { return load_lanes(arr, idx, full); }
  void store(double* arr, vd v) const {
    if (full) return store_unaligned(arr + e0, v);
    for (int l = lo; l < hi; ++l) arr[e0 + l] = v[l];
  }
  // Field c of the n per element of a [group][field][lane] array.
  vd load(const double* arr, int n, int c) const {
    const double* p = arr + (g * n + c) * kLanes;
    if (full) return load_unaligned(p);
    vd r;
    for (int l = 0; l < kLanes; ++l) r[l] = p[idx[l] - e0];
    return r;
  }
  void store(double* arr, int n, int c, vd v) const {
    double* p = arr + (g * n + c) * kLanes;
    if (full) return store_unaligned(p, v);
    for (int l = lo; l < hi; ++l) p[l] = v[l];
  }
};

// One group's live elements; the other lanes are computed on neutral inputs (no strain rate, so
// no yielding) and their results dropped.
template <int NN, bool Plastic>
void shell_batch(ShellBlock& b, const ShellMaterial& sm, const BlockConsts& k,
                 const ShellKernelArgs& a, const Group& gr, double* slots) {
  const double dt = k.dt, ks = kShellShearFactor, nw = 1.0 / NN;
  const PlaneStressJ2& law = sm.law;
  const vmask live = gr.live;

  // Node numbers per corner: a full group's 32 connectivity entries are one block, picked apart
  // in registers.
  vmask corner[4];
  if (gr.full && kLanes == 8) {
    typedef int32_t v16i __attribute__((vector_size(16 * sizeof(int32_t))));
    v16i lo, hi;
    std::memcpy(&lo, &b.conn[4 * gr.e0], sizeof(lo));
    std::memcpy(&hi, &b.conn[4 * gr.e0 + 16], sizeof(hi));
    corner[0] = __builtin_convertvector(
        __builtin_shufflevector(lo, hi, 0, 4, 8, 12, 16, 20, 24, 28), vmask);
    corner[1] = __builtin_convertvector(
        __builtin_shufflevector(lo, hi, 1, 5, 9, 13, 17, 21, 25, 29), vmask);
    corner[2] = __builtin_convertvector(
        __builtin_shufflevector(lo, hi, 2, 6, 10, 14, 18, 22, 26, 30), vmask);
    corner[3] = __builtin_convertvector(
        __builtin_shufflevector(lo, hi, 3, 7, 11, 15, 19, 23, 27, 31), vmask);
  } else {
    for (int n = 0; n < 4; ++n)
      for (int l = 0; l < kLanes; ++l) corner[n][l] = b.conn[4 * gr.idx[l] + n];
  }
  vd p[4][3], pm[4][3], v[4][3], w[4][3];
  const double* const field[9] = {a.x, a.y, a.z, a.vx, a.vy, a.vz, a.wx, a.wy, a.wz};
  for (int n = 0; n < NN; ++n) {
    const vmask off = corner[n];
    vd r[9];
    if (consecutive(off))
      for (int f = 0; f < 9; ++f) r[f] = load_unaligned(field[f] + off[0]);
    else
      for (int f = 0; f < 9; ++f) r[f] = gather(field[f], off);
    for (int i = 0; i < 3; ++i) {
      p[n][i] = r[i];
      v[n][i] = r[3 + i];
      w[n][i] = r[6 + i];
      pm[n][i] = p[n][i] - (0.5 * dt) * v[n][i];
    }
  }

  // Rates at the mid-step configuration: a discrete rigid rotation is a skew field there, so it
  // strains nothing (the Cayley transform of the rotation).
  vd em[3][3], xm[4], ym[4], zm[4], b1[4], b2[4];
  local_frame<NN>(pm, em, xm, ym, zm);
  const vd am = gradients<NN>(xm, ym, b1, b2);
  vd vl[4][3], wl[4][3];
  for (int n = 0; n < NN; ++n)
    for (int i = 0; i < 3; ++i) {
      vl[n][i] = em[i][0] * v[n][0] + em[i][1] * v[n][1] + em[i][2] * v[n][2];
      wl[n][i] = em[i][0] * w[n][0] + em[i][1] * w[n][1] + em[i][2] * w[n][2];
    }
  if constexpr (NN == 4) project_velocities(xm, ym, zm, vl, wl);
  vd dmx = b1[0] * vl[0][0], dmy = b2[0] * vl[0][1], gmxy = b2[0] * vl[0][0] + b1[0] * vl[0][1],
     kx = b1[0] * wl[0][1], ky = -b2[0] * wl[0][0], gkxy = b2[0] * wl[0][1] - b1[0] * wl[0][0],
     gxz = b1[0] * vl[0][2] + nw * wl[0][1], gyz = b2[0] * vl[0][2] - nw * wl[0][0];
  for (int n = 1; n < NN; ++n) {
    dmx += b1[n] * vl[n][0];
    dmy += b2[n] * vl[n][1];
    gmxy += b2[n] * vl[n][0] + b1[n] * vl[n][1];
    kx += b1[n] * wl[n][1];
    ky -= b2[n] * wl[n][0];
    gkxy += b2[n] * wl[n][1] - b1[n] * wl[n][0];
    gxz += b1[n] * vl[n][2] + nw * wl[n][1];
    gyz += b2[n] * vl[n][2] - nw * wl[n][0];
  }
  // The hourglass rates from the projected mid-step velocities (Belytschko-Tsay 1984: gamma = h -
  // (h.x) b1 - (h.y) b2 is orthogonal to the linear fields), here so that the mid-step geometry
  // and velocities need not be kept through the material update.
  const double* hv = kHourglassVector;
  vd qd[5] = {};
  if (NN == 4 && k.qh > 0) {
    const vd hxm = xm[0] - xm[1] + xm[2] - xm[3], hym = ym[0] - ym[1] + ym[2] - ym[3];
    for (int n = 0; n < 4; ++n) {
      const vd gm = hv[n] - hxm * b1[n] - hym * b2[n];
      qd[0] += gm * vl[n][0];
      qd[1] += gm * vl[n][1];
      qd[2] += gm * vl[n][2];
      qd[3] += gm * wl[n][0];
      qd[4] += gm * wl[n][1];
    }
  }
  // An eroded element's geometry may be anything: its lanes take no strain.
  const vd zero = {};
  dmx = live ? dmx : zero;
  dmy = live ? dmy : zero;
  gmxy = live ? gmxy : zero;
  kx = live ? kx : zero;
  ky = live ? ky : zero;
  gkxy = live ? gkxy : zero;
  gxz = live ? gxz : zero;
  gyz = live ? gyz : zero;

  // Through-thickness integration of the material update. The strain increment at z is
  // dm + z dk (membrane and bending), the transverse shear increment the same at every point.
  // The work and the thickness change are linear in the stresses, so they come from weighted
  // sums of the stresses before and after (N: sum w s, M: sum w zeta/2 s), not point by point.
  const int nip = k.nip, ns = 5 * nip;
  double* const stress = b.stress_lanes.data();
  double* const strain = b.plastic_strain_lanes.data();
  vd sig[5 * kShellMaxPoints], eps[kShellMaxPoints];
  if constexpr (Plastic)
    for (int kp = 0; kp < nip; ++kp) eps[kp] = gr.load(strain, nip, kp);
  const vd t = gr.load(b.thickness.data());
  const vd dgyz = (k.G * dt) * gyz, dgxz = (k.G * dt) * gxz;
  const vd ddm0 = dmx * dt, ddm1 = dmy * dt, ddm2 = gmxy * dt, ddk0 = kx * dt, ddk1 = ky * dt,
           ddk2 = gkxy * dt;
  // The elastic stress increments C dm and C dk (plane stress; dk scaled by t: z = zeta/2 t).
  const vd cm0 = law.c11 * ddm0 + law.c12 * ddm1, cm1 = law.c12 * ddm0 + law.c11 * ddm1,
           cm2 = law.G * ddm2;
  const vd tk0 = t * ddk0, tk1 = t * ddk1, tk2 = t * ddk2;
  const vd ck0 = law.c11 * tk0 + law.c12 * tk1, ck1 = law.c12 * tk0 + law.c11 * tk1,
           ck2 = law.G * tk2;
  vd no[5] = {}, mo[3] = {};  // sums before the update
  for (int kp = 0; kp < nip; ++kp) {
    vd* s = sig + 5 * kp;
    for (int c = 0; c < 5; ++c) s[c] = live ? gr.load(stress, ns, 5 * kp + c) : zero;
    const double wk = k.wk[kp], wz = k.wz[kp], zf = k.zf[kp];
    for (int c = 0; c < 5; ++c) no[c] += wk * s[c];
    for (int c = 0; c < 3; ++c) mo[c] += wz * s[c];
    s[0] += cm0 + zf * ck0;
    s[1] += cm1 + zf * ck1;
    s[2] += cm2 + zf * ck2;
    s[3] += dgyz;
    s[4] += dgxz;
  }
  vd ep_max = {};
  if constexpr (Plastic) {
    vd scale[kShellMaxPoints];
    for (vd& f : scale) f = splat(1.0);
    if (k.rate && dt > 0)
      for (int kp = 0; kp < nip; ++kp) {
        const vd z = k.zf[kp] * t;
        const vd rx = (ddm0 + z * ddk0) / dt, ry = (ddm1 + z * ddk1) / dt,
                 rxy = (ddm2 + z * ddk2) / dt;
        const vd r = vsqrt((4.0 / 3.0) * (rx * rx + ry * ry + rx * ry) + (1.0 / 3.0) * rxy * rxy);
        for (int l = 0; l < kLanes; ++l) scale[kp][l] = law.rate_factor(r[l]);
      }
    law.return_group(nip, sig, 5, eps, scale);
    for (int kp = 0; kp < nip; ++kp) ep_max = vmax(ep_max, eps[kp]);
  }
  vd nn[5] = {}, mn[3] = {};  // sums after
  for (int kp = 0; kp < nip; ++kp) {
    const vd* s = sig + 5 * kp;
    const double wk = k.wk[kp], wz = k.wz[kp];
    for (int c = 0; c < 5; ++c) nn[c] += wk * s[c];
    for (int c = 0; c < 3; ++c) mn[c] += wz * s[c];
  }
  // Work: sum_k w_k (0.5 (s_old + s_new) . de_k + k_s dt ... shear); thickness strain increment:
  // sum_k w_k ((1 - 2 nu) / E (ds_xx + ds_yy) - (de_xx + de_yy)) (plane stress, elastic part
  // compressible, plastic part incompressible).
  const vd work = 0.5 * (ddm0 * (no[0] + nn[0]) + ddm1 * (no[1] + nn[1]) + ddm2 * (no[2] + nn[2]) +
                         tk0 * (mo[0] + mn[0]) + tk1 * (mo[1] + mn[1]) + tk2 * (mo[2] + mn[2])) +
                  (0.5 * ks * dt) * ((no[3] + nn[3]) * gyz + (no[4] + nn[4]) * gxz);
  const vd dzz = k.zfac * ((nn[0] - no[0]) + (nn[1] - no[1])) -
                 (k.wsum * (ddm0 + ddm1) + k.wzsum * (tk0 + tk1));
  vd nxx = nn[0], nyy = nn[1], nxy = nn[2], mxx = t * mn[0], myy = t * mn[1], mxy = t * mn[2],
     qyz = nn[3], qzx = nn[4];
  // Element erosion by effective plastic strain (any point, as LS-DYNA's NUMFIP = 1): the
  // element stops carrying load from now on; its mass stays on the nodes.
  const vmask eroded = k.fail > 0 ? live & (ep_max >= k.fail) : vmask{};
  const vmask keep = live & ~eroded;  // carries load after this step
  // The dead lanes' stress is zero and stays so (an eroded element's stress is cleared).
  for (int c = 0; c < ns; ++c) gr.store(stress, ns, c, keep ? sig[c] : zero);
  if constexpr (Plastic)
    for (int kp = 0; kp < nip; ++kp) gr.store(strain, nip, kp, eps[kp]);
  gr.store(b.d_internal.data(), live ? work * am * t : zero);
  gr.store(b.thickness.data(), live ? t * (1.0 + dzz) : t);
  nxx *= t;
  nyy *= t;
  nxy *= t;
  mxx *= t;
  myy *= t;
  mxy *= t;
  qyz *= ks * t;
  qzx *= ks * t;

  // Forces at t(n) in the current frame.
  vd en[3][3], xn[4], yn[4], zn[4], c1[4], c2[4];
  local_frame<NN>(p, en, xn, yn, zn);
  const vd an = gradients<NN>(xn, yn, c1, c2);
  vd fl[4][3], ml[4][3];
  for (int n = 0; n < NN; ++n) {
    fl[n][0] = an * (c1[n] * nxx + c2[n] * nxy);
    fl[n][1] = an * (c2[n] * nyy + c1[n] * nxy);
    fl[n][2] = an * (c1[n] * qzx + c2[n] * qyz);
    ml[n][0] = an * (-c2[n] * myy - c1[n] * mxy - nw * qyz);
    ml[n][1] = an * (c1[n] * mxx + c2[n] * mxy + nw * qzx);
    ml[n][2] = vd{};
  }
  vd d_hourglass = {};
  if constexpr (NN == 4) {
    if (k.qh > 0) {
      // Hourglass forces in the current frame.
      const vd hxn = xn[0] - xn[1] + xn[2] - xn[3], hyn = yn[0] - yn[1] + yn[2] - yn[3];
      vd gn[4], bb = {};
      for (int n = 0; n < 4; ++n) {
        gn[n] = hv[n] - hxn * c1[n] - hyn * c2[n];
        bb += c1[n] * c1[n] + c2[n] * c2[n];
      }
      // Stiffnesses of the membrane, transverse and rotation modes, scaled like the plate they
      // stand in for (membrane E t, plate bending E t^3 / 12); the viscous form uses the same
      // stiffness times the element's wave transit time sqrt(A) / c.
      const vd t3bb = t * t * t * bb;
      const vd km = (k.qh * k.E / 8.0) * t * an * bb, kw = (k.qh * ks * k.G / 12.0) * t3bb,
               kr = (k.qh * k.E / 192.0) * t3bb * an;
      const vd kk[5] = {km, km, kw, kr, kr};
      vd st[5], hgf[5];
      for (int m = 0; m < 5; ++m) st[m] = gr.load(b.hg_lanes.data(), 5, m);
      if (k.stiff_hg) {
        for (int m = 0; m < 5; ++m) {
          const vd inc = kk[m] * dt * qd[m];
          hgf[m] = st[m] + inc;
          d_hourglass += (st[m] + 0.5 * inc) * qd[m] * dt;
        }
      } else {
        const vd hp = gr.load(b.hg_power.data());
        vd p_after = {}, p_before = {};
        for (int m = 0; m < 5; ++m) p_after += st[m] * qd[m];
        d_hourglass = (0.25 * (k.dt_prev2 + dt)) * (hp + p_after);
        const vd tv = vsqrt(an) * (1.0 / k.c_wave);
        for (int m = 0; m < 5; ++m) {
          hgf[m] = kk[m] * tv * qd[m];
          p_before += hgf[m] * qd[m];
        }
        // An eroding element keeps its hourglass state.
        gr.store(b.hg_power.data(), keep ? p_before : hp);
      }
      for (int m = 0; m < 5; ++m) gr.store(b.hg_lanes.data(), 5, m, keep ? hgf[m] : st[m]);
      for (int n = 0; n < 4; ++n) {
        fl[n][0] += hgf[0] * gn[n];
        fl[n][1] += hgf[1] * gn[n];
        fl[n][2] += hgf[2] * gn[n];
        ml[n][0] += hgf[3] * gn[n];
        ml[n][1] += hgf[4] * gn[n];
      }
    }
    project_forces(xn, yn, zn, fl, ml);
  }
  vd out[24];
  for (int n = 0; n < NN; ++n)
    for (int i = 0; i < 3; ++i) {
      const vd f = en[0][i] * fl[n][0] + en[1][i] * fl[n][1] + en[2][i] * fl[n][2];
      const vd mo = en[0][i] * ml[n][0] + en[1][i] * ml[n][1];
      out[6 * n + i] = keep ? f : zero;
      out[6 * n + 3 + i] = keep ? mo : zero;
    }
  for (int c = 6 * NN; c < 24; ++c) out[c] = zero;
  const vd mf = gr.load(b.mass_factor.data());
  const vd dts = stable_step(an, max_side(p, NN), NN == 3, k.c_wave) * vsqrt(mf);
  store_records(slots + 24 * b.offset, 24, gr.idx, gr.lo, gr.hi, gr.full, out);
  gr.store(b.dt_stable.data(), keep ? dts : splat(1e30));
  gr.store(b.d_hourglass.data(), keep ? d_hourglass : zero);
  if constexpr (Plastic)
    if (any(eroded))
      for (int l = gr.lo; l < gr.hi; ++l)
        if (eroded[l]) b.alive[gr.e0 + l] = 0;
}

template <int NN, bool Plastic>
void kernel(ShellBlock& b, const ShellMaterial& sm, const ShellKernelArgs& a, size_t begin,
            size_t end, double* slots) {
  const Material& mat = *sm.mat;
  BlockConsts k;
  k.E = mat.youngs;
  k.nu = mat.poisson;
  k.G = mat.shear_modulus();
  k.c_wave = std::sqrt(mat.youngs / ((1.0 - mat.poisson) * mat.density));
  k.dt = a.dt_prev;
  k.dt_prev2 = a.dt_prev2;
  k.zfac = (1.0 - 2.0 * mat.poisson) / mat.youngs;
  k.qh = NN == 4 ? b.hourglass.coefficient : 0.0;
  k.fail = Plastic ? sm.fail : 0.0;
  k.stiff_hg = b.hourglass.form == HourglassForm::stiffness;
  k.rate = Plastic && sm.law.cs_c > 0;
  k.nip = b.nip;
  k.wsum = k.wzsum = 0;
  for (int i = 0; i < kShellMaxPoints; ++i) {
    k.zf[i] = 0.5 * b.zeta[i];
    k.wk[i] = b.weight[i];
    k.wz[i] = k.wk[i] * k.zf[i];
    if (i < b.nip) {
      k.wsum += k.wk[i];
      k.wzsum += k.wz[i];
    }
  }
  if (begin >= end) return;
  const size_t ns = 5 * static_cast<size_t>(k.nip);
  for (size_t g = begin / kLanes; g * kLanes < end; ++g) {
    const Group gr(b, g, begin, end);
    if (!any(gr.live)) {  // eroded elements carry no load
      for (int l = gr.lo; l < gr.hi; ++l) {
        const size_t e = gr.e0 + l;
        double* out = slots + 24 * (b.offset + e);
        std::fill(out, out + 24, 0.0);
        b.d_internal[e] = b.d_hourglass[e] = 0.0;
        b.dt_stable[e] = 1e30;
      }
      continue;
    }
    // The next group's records: streams the hardware prefetcher is slow to follow among the
    // many a batch touches. (The force slots are written with streaming stores: no reads.)
    const size_t ahead = gr.e0 + kLanes;
    if (ahead + kLanes <= end) {
      lanes::prefetch_lines(&b.stress_lanes[ns * ahead], kLanes * ns);
      if (Plastic) lanes::prefetch_lines(&b.plastic_strain_lanes[k.nip * ahead], kLanes * k.nip);
    }
    shell_batch<NN, Plastic>(b, sm, k, a, gr, slots);
  }
  stream_fence();
}

}  // namespace

void shell_forces(ShellBlock& b, const ShellMaterial& m, const ShellKernelArgs& a, size_t begin,
                  size_t end, double* slots) {
  if (b.triangle) {
    if (m.plastic)
      kernel<3, true>(b, m, a, begin, end, slots);
    else
      kernel<3, false>(b, m, a, begin, end, slots);
  } else {
    if (m.plastic)
      kernel<4, true>(b, m, a, begin, end, slots);
    else
      kernel<4, false>(b, m, a, begin, end, slots);
  }
}

double shell_area(const double px[4], const double py[4], const double pz[4], bool triangle) {
  const int k = triangle ? 1 : 2, l = triangle ? 2 : 3;
  const double d1[3] = {px[k] - px[0], py[k] - py[0], pz[k] - pz[0]};
  const double d2[3] = {px[l] - px[triangle ? 0 : 1], py[l] - py[triangle ? 0 : 1],
                        pz[l] - pz[triangle ? 0 : 1]};
  const double c[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2],
                       d1[0] * d2[1] - d1[1] * d2[0]};
  return 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

double shell_stable_timestep(const double px[4], const double py[4], const double pz[4],
                             bool triangle, const Material& m) {
  double p[4][3];
  for (int n = 0; n < 4; ++n) {
    p[n][0] = px[n];
    p[n][1] = py[n];
    p[n][2] = pz[n];
  }
  const double c = std::sqrt(m.youngs / ((1.0 - m.poisson) * m.density));
  return stable_step(shell_area(px, py, pz, triangle), max_side(p, triangle ? 3 : 4), triangle, c);
}

}  // namespace legsim
