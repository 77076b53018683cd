#pragma once
// What the one-point (fe/foam.cpp) and fully integrated (fe/foam_full.cpp) foam kernels share:
// the element's nodal data and its stable step and bulk viscosity.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fe/hex8.hpp"
#include "fe/hex_shape.hpp"

namespace legsim::foam_kernel {

// Positions at t(n), velocities at t(n-1/2) and the mid-step positions of one element's nodes.
struct ElementNodes {
  double x[8], y[8], z[8], vx[8], vy[8], vz[8], xm[8], ym[8], zm[8];

  void gather(const int32_t* cn, const HexKernelArgs& a, double dt) {
    for (int n = 0; n < 8; ++n) {
      const int32_t k = cn[n];
      x[n] = a.x[k];
      y[n] = a.y[k];
      z[n] = a.z[k];
      vx[n] = a.vx[k];
      vy[n] = a.vy[k];
      vz[n] = a.vz[k];
      xm[n] = x[n] - 0.5 * dt * vx[n];
      ym[n] = y[n] - 0.5 * dt * vy[n];
      zm[n] = z[n] - 0.5 * dt * vz[n];
    }
  }
};

// Rate of deformation d at the mid-step configuration, L = (dv/dxi) (dx/dxi)^-1 at the centre
// (the centre gradients of hex8.cpp in product form); returns the mid-step centre volume, or
// `fallback` (with d = 0) where that configuration is degenerate.
inline double centre_rate_of_deformation(const ElementNodes& en, double fallback, double d[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) d[i][k] = 0.0;
  double jm[3][3], jmi[3][3] = {}, jv[3][3], l[3][3];
  hex_shape::centre_jacobian(en.xm, en.ym, en.zm, jm);
  const double detm = hex_shape::invert3(jm, jmi);
  if (!(detm > 0)) return fallback;
  hex_shape::centre_jacobian(en.vx, en.vy, en.vz, jv);
  hex_shape::mat_mul3(jv, jmi, l);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) d[i][k] = 0.5 * (l[i][k] + l[k][i]);
  return 8.0 * detm;
}

struct StepAndViscosity {
  double dt_stable = 0;  // s
  double q = 0;          // bulk viscosity pressure, Pa
  double c_wave = 0;     // the current wave speed c lc / lc0, m/s (also the viscous hourglass's)
};

// The characteristic length of a hexahedron from its centre gradients bn (as hex8.cpp): the
// smallest dimension of a brick.
inline double characteristic_length(const double bn[3][8]) {
  double g00 = 0, g11 = 0, g22 = 0, g01 = 0, g12 = 0, g02 = 0;
  for (int n = 0; n < 8; ++n) {
    g00 += bn[0][n] * bn[0][n];
    g11 += bn[1][n] * bn[1][n];
    g22 += bn[2][n] * bn[2][n];
    g01 += bn[0][n] * bn[1][n];
    g12 += bn[1][n] * bn[2][n];
    g02 += bn[0][n] * bn[2][n];
  }
  const double gmax =
      std::max({g00 + std::abs(g01) + std::abs(g02), g11 + std::abs(g01) + std::abs(g12),
                g22 + std::abs(g02) + std::abs(g12)});
  return 1.0 / std::sqrt(2.0 * gmax);
}

// Stable step and bulk viscosity (q1 quadratic, q2 linear, in compression: trd, the trace of the
// rate of deformation, < 0) from the current centre gradients bn and the initial characteristic
// length lc0. The foam's law gives each principal direction a nominal stress (force per initial
// area) of its own nominal strain, so a direction's stiffness is tangent A0 / L0 whatever its
// stretch, and its wave crosses the element in L0 / sqrt(tangent / rho0): the step of the
// initial shape. In the current configuration that is a wave speed c lc / lc0, used here, so an
// element crushed to a fifth keeps its initial step instead of a fifth of it (which took mass
// scaling of crushed pads). The linear bulk viscosity takes the same wave speed: its pressure
// rho lc q2 c_wave (-trd) is then, in a uniaxial crush to height h, a force rho0 q2 c A0 dh/dt,
// a dashpot of the initial shape's damping ratio q2 at any crush. With c it grew as L0 / h: an
// element flattened to 0.44 % of its height against the TRL block was damped at 14 times
// critical, its step fell as h / (2 q2 c) and mass scaling added mass until the run broke
// (trl-lateral-4, level 1, docs/validation.md). The quadratic term is bounded by the closing
// speed (q1 |dh/dt|) and stays as it was. The viscous stress eta D adds a diffusion limit
// dt <= lc^2 rho / (2 eta).
inline StepAndViscosity step_and_viscosity(const double bn[3][8], double lc0, double tangent,
                                           double rho0, double rho, double trd, double q1,
                                           double q2, double eta) {
  const double lc = characteristic_length(bn);
  const double c = std::sqrt(tangent / rho0);
  const double c_wave = lc0 > 0 ? c * lc / lc0 : c;
  StepAndViscosity out;
  out.c_wave = c_wave;
  double qv = 0;
  if (trd < 0) {
    out.q = rho * lc * (q1 * lc * trd * trd - q2 * c_wave * trd);
    qv = q1 * lc * -trd + q2 * c_wave;
  }
  out.dt_stable = lc / (qv + std::sqrt(qv * qv + c_wave * c_wave));
  if (eta > 0) out.dt_stable = std::min(out.dt_stable, lc * lc * rho / (2.0 * eta));
  return out;
}

}  // namespace legsim::foam_kernel
