#pragma once
// Eight-node hexahedron with one-point integration and Flanagan-Belytschko hourglass control
// (Flanagan & Belytschko, "A uniform strain hexahedron and quadrilateral with orthogonal
// hourglass control", IJNME 17, 1981). Large deformation, Jaumann rate of Cauchy stress, strain
// rates at the mid-step configuration (so a rigid rotation gives exactly zero strain), forces at
// the end-of-step configuration.
//
// Elements are grouped in homogeneous blocks (one part: one material, one hourglass control); a
// block's state is structure of arrays, and the kernel writes each element's 24 nodal forces to
// its own slot so that assembly is a race-free gather in fixed order.
#include <array>
#include <cstdint>
#include <vector>

#include "core/curve.hpp"
#include "fe/hourglass.hpp"
#include "fe/material.hpp"

namespace legsim {

struct HexBlock {
  int part = -1;      // index into Model::parts
  int material = -1;  // index into Model::materials
  HourglassControl hourglass;
  // 2x2x2 Gauss points instead of one (LS-DYNA solid ELFORM 2; foams only, fe/foam.hpp): no
  // hourglass modes, so no hourglass control.
  bool full_integration = false;
  size_t offset = 0;  // first element's slot in the global element-force array (24 doubles each)

  std::vector<int32_t> conn;     // 8 node indices per element
  std::vector<int64_t> elem_id;  // user ids
  std::vector<int32_t> region;   // region label (0 = none)

  // State (structure of arrays).
  std::array<std::vector<double>, 6> stress;  // Cauchy stress xx yy zz xy yz zx, Pa
  std::vector<double> plastic_strain;         // effective plastic strain
  // The 12 generalized hourglass forces (mode m, direction i) of element e at
  // hg_force[(3 m + i) size() + e]: slot by slot, so a batch of W elements loads each at once.
  std::vector<double> hg_force;
  std::vector<double> hg_power;          // their power with the velocity before them
  std::vector<double> volume;            // current, m^3
  std::vector<double> volume0;           // initial (exact), m^3
  std::vector<double> bulk_q;            // bulk viscosity pressure, Pa
  std::vector<double> dt_stable;         // element stable step (before the scale factor), s
  std::vector<double> d_internal;        // internal work this cycle, J
  std::vector<double> d_hourglass;       // hourglass work this cycle, J
  std::vector<double> hourglass_energy;  // hourglass work since the start, J (field output)
  std::vector<uint8_t> alive;
  std::vector<double> history;  // material history (foams, fe/foam.hpp)

  size_t size() const { return elem_id.size(); }
  void resize_state();
};

struct HexMaterial {
  const Material* mat = nullptr;
  const Curve* hardening = nullptr;
  const Curve* foam_loading = nullptr;  // foams (fe/foam.hpp)
  const Curve* foam_unloading = nullptr;
};

struct HexKernelArgs {
  const double *x, *y, *z;     // positions at t(n)
  const double *vx, *vy, *vz;  // velocities at t(n-1/2)
  double dt_prev;              // t(n) - t(n-1): the step over which those velocities acted
  double dt_prev2;             // t(n-1) - t(n-2)
  double q1, q2;               // bulk viscosity (quadratic, linear)
  const double *x0 = nullptr, *y0 = nullptr, *z0 = nullptr;  // initial positions (foams)
};

// Result of a block pass: the first element found inverted, if any (index into the block).
struct HexKernelStatus {
  int64_t inverted = -1;
};

// Computes stresses at t(n) and the element nodal forces (internal + hourglass, as the force the
// element exerts ON the nodes is -f: `force` receives f_int, to be subtracted) for elements
// [begin, end) of the block. Writes force[24 * (offset + e) ...].
HexKernelStatus hex_forces(HexBlock& b, const HexMaterial& m, const HexKernelArgs& a, size_t begin,
                           size_t end, double* force);

// Exact volume of a trilinear hexahedron (2x2x2 Gauss), for lumped masses.
double hex_volume_exact(const double xe[8], const double ye[8], const double ze[8]);

// Shape-function gradients at the centre and the centre-Jacobian volume (8 det J0).
// Returns the volume; b[3][8] receives dN_I/dx_i.
double hex_centre_gradients(const double xe[8], const double ye[8], const double ze[8],
                            double b[3][8]);

}  // namespace legsim
