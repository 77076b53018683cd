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
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "core/curve.hpp"
#include "fe/hourglass.hpp"
#include "fe/j2_plane_stress.hpp"
#include "fe/material.hpp"
#include "fe/shell_lanes.hpp"

namespace legsim {

inline constexpr int kShellMaxPoints = 10;

// Storage on 64-byte boundaries: a batch's vector of kLanes doubles is then one cache line.
template <class T>
struct LaneAllocator {
  using value_type = T;
  LaneAllocator() = default;
  template <class U>
  LaneAllocator(const LaneAllocator<U>&) {}
  T* allocate(size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
  }
  void deallocate(T* p, size_t) { ::operator delete(p, std::align_val_t(64)); }
  friend bool operator==(const LaneAllocator&, const LaneAllocator&) { return true; }
};
using LaneVector = std::vector<double, LaneAllocator<double>>;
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
  // Per-element records in groups of kLanes consecutive elements, each group stored field by
  // field with one value per lane ([group][field][lane]): the kernel's batch reads and writes a
  // field as one vector, without transposes. Padded to whole groups. Use the accessors below.
  LaneVector stress_lanes;          // 5 per point: xx yy xy yz zx (local), Pa
  LaneVector plastic_strain_lanes;  // 1 per point: effective plastic strain
  LaneVector hg_lanes;              // 5 per element: hourglass generalized forces x y w rx ry
  std::vector<double> hg_power;
  std::vector<double> dt_stable, d_internal, d_hourglass;
  std::vector<double> hourglass_energy;  // hourglass work since the start, J (field output)
  std::vector<double> mass_factor;       // (physical + added) / physical element mass
  std::vector<uint8_t> alive;

  size_t size() const { return elem_id.size(); }
  int nodes_per_element() const { return triangle ? 3 : 4; }

  // Where field c of the n per element of element e lies in a [group][field][lane] array.
  static size_t lane_index(size_t e, int c, int n) {
    return (e / kLanes * static_cast<size_t>(n) + static_cast<size_t>(c)) * kLanes + e % kLanes;
  }
  // Stress component c (xx yy xy yz zx) at through-thickness point k of element e.
  double& stress(size_t e, int k, int c) { return stress_lanes[lane_index(e, 5 * k + c, 5 * nip)]; }
  double stress(size_t e, int k, int c) const {
    return stress_lanes[lane_index(e, 5 * k + c, 5 * nip)];
  }
  double& plastic_strain(size_t e, int k) { return plastic_strain_lanes[lane_index(e, k, nip)]; }
  double plastic_strain(size_t e, int k) const {
    return plastic_strain_lanes[lane_index(e, k, nip)];
  }
  double& hg(size_t e, int m) { return hg_lanes[lane_index(e, m, 5)]; }
  double hg(size_t e, int m) const { return hg_lanes[lane_index(e, m, 5)]; }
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
// The elements go through in their groups of kLanes (fe/shell_lanes.hpp), one per vector lane,
// the eroded ones and those outside [begin, end) masked; an element's bits do not depend on the
// lanes beside it or on [begin, end). Calls on ranges that do not share a group (ends at
// multiples of kLanes or at the block's end) may run in parallel.
void shell_forces(ShellBlock& b, const ShellMaterial& m, const ShellKernelArgs& a, size_t begin,
                  size_t end, double* slots);

// Stable step of one element (before the scale factor) from its current geometry: the membrane
// dilatation frequency of a one-point element, L_s / sqrt(E / ((1 - nu) rho)).
double shell_stable_timestep(const double px[4], const double py[4], const double pz[4],
                             bool triangle, const Material& m);

// Area of the element (the quad's bilinear area: half the diagonals' cross product).
double shell_area(const double px[4], const double py[4], const double pz[4], bool triangle);

}  // namespace legsim
