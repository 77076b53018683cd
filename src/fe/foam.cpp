#include "fe/foam.hpp"

#include <algorithm>
#include <cmath>

#include "fe/foam_kernel.hpp"
#include "fe/hex_shape.hpp"

namespace legsim {

FoamLaw::FoamLaw(const Material& m, const Curve* load_curve, const Curve* unload_curve)
    : loading(load_curve),
      unloading(unload_curve),
      k_load(m.foam_loading_modulus),
      k_unload(m.foam_unloading_modulus),
      unload_scale(m.foam_unloading_scale),
      slope(m.hysteresis_slope),
      tension_modulus(m.youngs),
      tension_cutoff(m.tension_cutoff),
      ec(m.compaction_strain) {
  if (!(slope > 0)) slope = 100.0 * (loading ? loading->max_slope() : k_load);
}

double FoamLaw::update(double& s_hyst, double e_prev, double e, double& tangent) const {
  if (e <= 0) {
    s_hyst = std::max(tension_modulus * e, -tension_cutoff);
    tangent = std::max(tangent, tension_modulus);
    return s_hyst;
  }
  const double hi = f_load(e), lo = std::min(f_unload(e), hi);
  s_hyst = std::clamp(s_hyst + slope * (e - e_prev), lo, hi);
  // The hysteresis part and the lock-up act in parallel (the stress is their sum), so their
  // stiffnesses add: the larger alone put a crushed pad's step 13 % above its limit at r = 1.9.
  tangent = std::max(tangent, std::max(slope, tension_modulus) + lockup_tangent(e));
  return s_hyst + lockup(e);
}

namespace {

// Cyclic Jacobi sweeps on a (in place), accumulating the rotations into the columns of v
// (Golub & Van Loan, Matrix Computations, 8.5.2); stops when the off-diagonal part is below
// tol2 times the diagonal (both as squared norms).
void jacobi_sweeps(double a[3][3], double v[3][3], double tol2) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= tol2 * diag) return;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        // The smaller of the two rotations (|angle| <= 45 deg) that zero a[p][q]: from a good
        // starting basis the columns then stay close to where they were.
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
}

}  // namespace

void symmetric_eigen3(const double a_in[3][3], double w[3], double v[3][3]) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      a[i][j] = a_in[i][j];
      v[i][j] = i == j ? 1.0 : 0.0;
    }
  jacobi_sweeps(a, v, 1e-30);
  int idx[3] = {0, 1, 2};
  std::sort(idx, idx + 3, [&](int i, int j) { return a[i][i] < a[j][j]; });
  double vs[3][3];
  for (int c = 0; c < 3; ++c) {
    w[c] = a[idx[c]][idx[c]];
    for (int r = 0; r < 3; ++r) vs[r][c] = v[r][idx[c]];
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[r][c] = vs[r][c];
}

void symmetric_eigen3_from(const double a_in[3][3], double w[3], double v[3][3]) {
  // a' = V^T A V in the starting basis.
  double av[3][3], a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      av[i][j] = a_in[i][0] * v[0][j] + a_in[i][1] * v[1][j] + a_in[i][2] * v[2][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      a[i][j] = v[0][i] * av[0][j] + v[1][i] * av[1][j] + v[2][i] * av[2][j];
  // Symmetrise against round-off, then finish to a relative off-diagonal of 1e-8: the eigenvalues
  // (the stretches) are then exact to 1e-16 relative, and from last cycle's basis one sweep
  // usually gets there (two at 1e-12, which cost 10 % of a leg run).
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) a[i][j] = a[j][i] = 0.5 * (a[i][j] + a[j][i]);
  jacobi_sweeps(a, v, 1e-16);
  for (int c = 0; c < 3; ++c) w[c] = a[c][c];
}

namespace {
using hex_shape::centre_jacobian;
using hex_shape::invert3;
using hex_shape::kGamma;
using hex_shape::mat_mul3;
}  // namespace

void foam_prepare(HexBlock& b, const double* x0, const double* y0, const double* z0) {
  if (b.full_integration) return foam_full_prepare(b, x0, y0, z0);
  const size_t ne = b.size();
  b.history.assign(kFoamHistory * ne, 0.0);
  for (size_t e = 0; e < ne; ++e) {
    auto h = [&](int slot) -> double& { return b.history[slot * ne + e]; };
    for (int i = 0; i < 3; ++i) h(6 + 3 * i + i) = 1.0;  // basis: the global axes
    double px[8], py[8], pz[8], j0[3][3], ji[3][3] = {};
    for (int n = 0; n < 8; ++n) {
      const int32_t k = b.conn[8 * e + n];
      px[n] = x0[k];
      py[n] = y0[k];
      pz[n] = z0[k];
    }
    centre_jacobian(px, py, pz, j0);
    // A degenerate initial element keeps J0^-1 = 0: the mesh check rejects it before the run.
    if (invert3(j0, ji) != 0.0)
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) h(15 + 3 * i + k) = ji[i][k];
    double bn0[3][8] = {};
    hex_shape::centre_gradients(px, py, pz, bn0);
    h(kFoamLengthSlot) = foam_kernel::characteristic_length(bn0);
  }
}

HexKernelStatus foam_hex_forces_scalar(HexBlock& b, const HexMaterial& hm, const HexKernelArgs& a,
                                       size_t begin, size_t end, double* force) {
  HexKernelStatus status;
  const Material& mat = *hm.mat;
  const FoamLaw law(mat, mat.foam_loading_curve >= 0 ? hm.foam_loading : nullptr,
                    mat.foam_unloading_curve >= 0 ? hm.foam_unloading : nullptr);
  const double rho0 = mat.density, eta = mat.foam_damping, dt = a.dt_prev;
  const bool stiff_hg = b.hourglass.form == HourglassForm::stiffness;
  const double qh = b.hourglass.coefficient;
  const size_t ne = b.size();
  for (size_t e = begin; e < end; ++e) {
    double* fe = force + 24 * (b.offset + e);
    if (!b.alive[e]) {
      std::fill(fe, fe + 24, 0.0);
      b.d_internal[e] = b.d_hourglass[e] = 0.0;
      b.dt_stable[e] = 1e30;
      continue;
    }
    foam_kernel::ElementNodes en;
    en.gather(&b.conn[8 * e], a, dt);
    const double *xe = en.x, *ye = en.y, *ze = en.z, *vx = en.vx, *vy = en.vy, *vz = en.vz;
    double bn[3][8];
    const double vn = hex_shape::centre_gradients(xe, ye, ze, bn);
    if (!(vn > 0)) {
      if (status.inverted < 0) status.inverted = static_cast<int64_t>(e);
      std::fill(fe, fe + 24, 0.0);
      b.dt_stable[e] = 0;
      continue;
    }
    auto h = [&](int slot) -> double& { return b.history[slot * ne + e]; };
    double j0i[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) j0i[i][k] = h(15 + 3 * i + k);
    double d[3][3];
    const double vm = foam_kernel::centre_rate_of_deformation(en, vn, d);
    // Deformation gradient F = J J0^-1 at the centre and the left Cauchy-Green tensor F F^T.
    double jc[3][3], f[3][3];
    centre_jacobian(xe, ye, ze, jc);
    mat_mul3(jc, j0i, f);
    double bl[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k)
        bl[i][k] = f[i][0] * f[k][0] + f[i][1] * f[k][1] + f[i][2] * f[k][2];
    double lam2[3], nv[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) nv[i][k] = h(6 + 3 * i + k);
    symmetric_eigen3_from(bl, lam2, nv);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) h(6 + 3 * i + k) = nv[i][k];
    const double J = vn / b.volume0[e];
    double sp[3], tangent = 0, hg_modulus = 0;
    for (int i = 0; i < 3; ++i) {
      const double lam = std::sqrt(std::max(lam2[i], 0.0));
      const double eps = 1.0 - lam;
      const double pc = law.update(h(2 * i), h(2 * i + 1), eps, tangent);
      hg_modulus = std::max(hg_modulus, law.hourglass_modulus(eps));
      h(2 * i + 1) = eps;
      sp[i] = -pc * lam / J;  // Cauchy, tension positive
    }
    double s[6];
    const int ii[6] = {0, 1, 2, 0, 1, 2}, jj[6] = {0, 1, 2, 1, 2, 0};
    for (int c = 0; c < 6; ++c) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += sp[k] * nv[ii[c]][k] * nv[jj[c]][k];
      s[c] = v + eta * d[ii[c]][jj[c]];
    }
    // Stable step and bulk viscosity (foam_kernel.hpp), with the current tangent.
    const double rho = rho0 / J;
    const double trd = d[0][0] + d[1][1] + d[2][2];
    const auto sv = foam_kernel::step_and_viscosity(bn, h(kFoamLengthSlot), tangent, rho0, rho, trd,
                                                    a.q1, a.q2, eta);
    const double q = sv.q;
    b.dt_stable[e] = sv.dt_stable;
    double work = 0;
    const double dv[6] = {d[0][0], d[1][1], d[2][2], d[0][1], d[1][2], d[2][0]};
    for (int cc = 0; cc < 3; ++cc) work += 0.5 * (b.stress[cc][e] + s[cc]) * dv[cc];
    for (int cc = 3; cc < 6; ++cc) work += (b.stress[cc][e] + s[cc]) * dv[cc];
    work -= 0.5 * (b.bulk_q[e] + q) * trd;
    b.d_internal[e] = work * vm * dt;
    b.bulk_q[e] = q;
    b.volume[e] = vn;
    for (int cc = 0; cc < 6; ++cc) b.stress[cc][e] = s[cc];
    const double sxx = s[0] - q, syy = s[1] - q, szz = s[2] - q;
    for (int n = 0; n < 8; ++n) {
      const double bx = bn[0][n], by = bn[1][n], bz = bn[2][n];
      fe[3 * n + 0] = vn * (sxx * bx + s[3] * by + s[5] * bz);
      fe[3 * n + 1] = vn * (s[3] * bx + syy * by + s[4] * bz);
      fe[3 * n + 2] = vn * (s[5] * bx + s[4] * by + szz * bz);
    }
    if (qh > 0) {
      double g[4][8], qd[4][3];
      for (int m = 0; m < 4; ++m) {
        double hx = 0, hy = 0, hz = 0;
        for (int n = 0; n < 8; ++n) {
          hx += kGamma[m][n] * xe[n];
          hy += kGamma[m][n] * ye[n];
          hz += kGamma[m][n] * ze[n];
        }
        for (int n = 0; n < 8; ++n)
          g[m][n] = kGamma[m][n] - (hx * bn[0][n] + hy * bn[1][n] + hz * bn[2][n]);
        qd[m][0] = qd[m][1] = qd[m][2] = 0;
        for (int n = 0; n < 8; ++n) {
          qd[m][0] += vx[n] * g[m][n];
          qd[m][1] += vy[n] * g[m][n];
          qd[m][2] += vz[n] * g[m][n];
        }
      }
      auto st = [&](int c) -> double& { return b.hg_force[c * ne + e]; };
      double hg[4][3];
      if (stiff_hg) {
        double bb = 0;
        for (int i = 0; i < 3; ++i)
          for (int n = 0; n < 8; ++n) bb += bn[i][n] * bn[i][n];
        // With the current loading tangent: the compacted foam's hourglass modes stiffen with it.
        const double k = qh * hg_modulus * vn * bb / 24.0;
        // The stored force is k times the hourglass displacement: where k falls, it falls with it
        // (the released energy is dissipated), or it would push back harder than it was loaded.
        double& k_prev = h(kFoamHistory - 1);
        if (k < k_prev)
          for (int q = 0; q < 12; ++q) st(q) *= k / k_prev;
        k_prev = k;
        double w = 0;
        for (int m = 0; m < 4; ++m)
          for (int i = 0; i < 3; ++i) {
            const double inc = k * dt * qd[m][i];
            hg[m][i] = st(3 * m + i) + inc;
            w += (st(3 * m + i) + 0.5 * inc) * qd[m][i] * dt;
            st(3 * m + i) = hg[m][i];
          }
        b.d_hourglass[e] = w;
      } else {
        double p_after = 0;
        for (int m = 0; m < 4; ++m)
          for (int i = 0; i < 3; ++i) p_after += st(3 * m + i) * qd[m][i];
        b.d_hourglass[e] = 0.25 * (a.dt_prev2 + dt) * (b.hg_power[e] + p_after);
        // With the current wave speed (foam_kernel.hpp), as the bulk viscosity: with c, the damper
        // of an element crushed to 5 % passed its explicit limit 2 m / C = V^(1/3) / (8 qh c)
        // (FoamSolid.CrushedToFivePercentKeepsRunning broke at 0.9 of the step).
        const double cv = 0.25 * qh * rho * sv.c_wave * std::cbrt(vn * vn);
        double p_before = 0;
        for (int m = 0; m < 4; ++m)
          for (int i = 0; i < 3; ++i) {
            hg[m][i] = cv * qd[m][i];
            st(3 * m + i) = hg[m][i];
            p_before += hg[m][i] * qd[m][i];
          }
        b.hg_power[e] = p_before;
      }
      for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) {
          double fsum = 0;
          for (int m = 0; m < 4; ++m) fsum += hg[m][i] * g[m][n];
          fe[3 * n + i] += fsum;
        }
    } else {
      b.d_hourglass[e] = 0.0;
    }
  }
  return status;
}

}  // namespace legsim
