#pragma once
// Shell elements for thin layers (cortical bone over trabecular solids, plates of the rig):
//  - the four-node Belytschko-Tsay quadrilateral (Belytschko, Lin & Tsay, "Explicit algorithms for
//    the nonlinear dynamics of shells", CMAME 42, 1984): co-rotational frame, one in-plane point,
//    Mindlin kinematics with transverse shear correction 5/6, hourglass control (viscous or
//    stiffness), and the warping correction by rigid-body projection (Belytschko & Leviathan,
//    "Projection schemes for one-point quadrature shell elements", CMAME 115, 1994);
//  - the three-node C0 triangle of Belytschko, Stolarski & Carpenter ("A C0 triangular plate
//    element with one-point quadrature", IJNME 20, 1984): constant membrane strain, linear
//    rotation field, co-rotational.
// Stresses live in the co-rotational frame (xx, yy, xy, yz, zx per through-thickness point), so
// the frame's rotation is the objective update. Forces and moments go to per-element slots
// (6 per node: fx fy fz mx my mz) for a race-free gather in fixed order.
#include <array>
#include <cstdint>
#include <vector>

#include "core/curve.hpp"
#include "fe/hourglass.hpp"
#include "fe/j2_plane_stress.hpp"
#include "fe/material.hpp"

namespace legsim {

inline constexpr int kShellMaxPoints = 10;
inline constexpr double kShellShearFactor = 5.0 / 6.0;  // Mindlin-Reissner shear correction

struct ShellBlock {
  int part = -1, material = -1;
  HourglassControl hourglass;
  bool triangle = false;  // BSC triangles; otherwise Belytschko-Tsay quads
  int nip = 5;            // through-thickness points
  std::array<double, kShellMaxPoints> zeta{}, weight{};  // Gauss points on [-1, 1], weights sum 1
  size_t offset = 0;  // first element's slot index in the component's slot array

  std::vector<int32_t> conn;  // 4 node indices per element (triangles: the 4th repeats the 3rd)
  std::vector<int64_t> elem_id;
  std::vector<int32_t> region;
  std::vector<double> thickness0, thickness;  // m
  std::vector<double> area0;                  // m^2
  std::vector<double> stress;                 // 5 per point per element: xx yy xy yz zx (local), Pa
  std::vector<double> plastic_strain;         // per point
  std::vector<double> hg;  // 5 per element: hourglass generalized forces x y w rx ry
  std::vector<double> hg_power;
  std::vector<double> dt_stable, d_internal, d_hourglass;
  std::vector<double> mass_factor;  // (physical + added) / physical element mass
  std::vector<uint8_t> alive;

  size_t size() const { return elem_id.size(); }
  int nodes_per_element() const { return triangle ? 3 : 4; }
  void resize_state();
  void set_points(int n);  // Gauss-Legendre points and weights for n points through the thickness
};

struct ShellMaterial {
  const Material* mat = nullptr;
  PlaneStressJ2 law;
  bool plastic = false;
  double fail = 0;  // effective plastic strain at erosion; 0: none
  ShellMaterial() = default;
  ShellMaterial(const Material& m, const Curve* hardening);
};

struct ShellKernelArgs {
  const double *x, *y, *z;     // positions at t(n)
  const double *vx, *vy, *vz;  // velocities at t(n-1/2)
  const double *wx, *wy, *wz;  // angular velocities at t(n-1/2)
  double dt_prev = 0;          // t(n) - t(n-1)
  double dt_prev2 = 0;         // t(n-1) - t(n-2)
};

// Updates stresses to t(n) and writes 6 * nodes_per_element internal force/moment components of
// each element [begin, end) to slots[24 * (offset + e) ...] (f_int: the force the element needs).
// The alive elements go through in batches of kLanes (fe/shell_lanes.hpp), one per vector lane;
// an element's bits do not depend on the batch it shares or on [begin, end).
void shell_forces(ShellBlock& b, const ShellMaterial& m, const ShellKernelArgs& a, size_t begin,
                  size_t end, double* slots);

// Stable step of one element (before the scale factor) from its current geometry: the membrane
// dilatation frequency of a one-point element, L_s / sqrt(E / ((1 - nu) rho)).
double shell_stable_timestep(const double px[4], const double py[4], const double pz[4],
                             bool triangle, const Material& m);

// Area of the element (the quad's bilinear area: half the diagonals' cross product).
double shell_area(const double px[4], const double py[4], const double pz[4], bool triangle);

}  // namespace legsim
