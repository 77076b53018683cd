#pragma once
// Programmatic rigid-body models for the tests (SI units).
#include <cmath>
#include <functional>
#include "../engine/model_builder.hpp"  // add_curve

#include "engine/model.hpp"
#include "engine/solver.hpp"

namespace legsim::test {

// A body defined by mass, CG and inertia (global axes), with no elements.
inline RigidBodyDef direct_body(int64_t id, double mass, Vec3 cg, Mat3 inertia) {
  RigidBodyDef b;
  b.id = id;
  b.name = "body" + std::to_string(id);
  b.given_inertia = true;
  b.mass = mass;
  b.cg = cg;
  b.inertia = inertia;
  return b;
}

inline Mat3 diag(double a, double b, double c) {
  Mat3 m;
  m(0, 0) = a;
  m(1, 1) = b;
  m(2, 2) = c;
  return m;
}

// Complete elliptic integral of the first kind K(k) by the arithmetic-geometric mean
// (Abramowitz & Stegun 17.6): K = pi / (2 AGM(1, sqrt(1 - k^2))).
inline double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return 3.14159265358979323846 / (2.0 * a);
}

// Observer-free stepping: calls f after every cycle.
inline void run_cycles(Solver& s, int64_t n, const std::function<void(const State&)>& f = {}) {
  for (int64_t i = 0; i < n; ++i) {
    s.cycle();
    if (f) f(s.state());
  }
}

}  // namespace legsim::test
