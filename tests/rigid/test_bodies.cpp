// Rigid-body dynamics against closed-form solutions: the torque-free asymmetric top (Landau &
// Lifshitz, Mechanics, section 37: Jacobi elliptic functions), the large-amplitude pendulum,
// rigid parts and nodal rigid bodies carrying finite elements, thread independence.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>
#include <cstring>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "../engine/model_builder.hpp"
#include "engine/component.hpp"
#include "rigid_builder.hpp"

using namespace legsim;
using namespace legsim::test;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;

Vec3 angular_momentum(const RigidBodyState& b, const Mat3& j_body) {
  return b.rotation * (j_body * transpose_times(b.rotation, b.angular_velocity));
}

// The pendulum of the tests: a 1 kg body on a massless arm of length L about a revolute joint at
// the origin with axis z, released from theta0 measured from the downward vertical (-y).
Model pendulum(double theta0, double length, double dt, double end_time) {
  Model m;
  const Vec3 cg{length * std::sin(theta0), -length * std::cos(theta0), 0};
  m.rigid.bodies.push_back(direct_body(1, 1.0, cg, diag(1e-3, 1e-3, 1e-3)));
  JointDef j;
  j.id = 1;
  j.kind = JointKind::revolute;
  j.body_a = 0;
  j.body_b = 1;
  j.point = {0, 0, 0};
  j.axis = {0, 0, 1};
  j.output_frame = JointFrame::body_b;  // the bob's axes: x along the arm, away from the pivot
  m.rigid.joints.push_back(j);
  m.controls.gravity = {0, -kG, 0};
  m.controls.end_time = end_time;
  m.controls.max_timestep = dt;
  m.finalize();
  return m;
}
}  // namespace

// Torque-free body with I1 < I2 < I3 spun near the intermediate axis: |L| and the energy stay
// constant and the intermediate-axis component of omega (body frame) changes sign every
// 2 K(k) / lambda (Landau & Lifshitz section 37, case L^2 > 2 E I2): the Dzhanibekov flip.
TEST(FreeBody, AsymmetricTopConservesMomentumEnergyAndFlipsWithJacobiPeriod) {
  const double i1 = 1, i2 = 2, i3 = 3;
  const Vec3 w0{0.01, 5.0, 0.1};
  Model m;
  RigidBodyDef b = direct_body(1, 2.0, {0.1, 0.2, 0.3}, diag(i1, i2, i3));
  b.given_velocity = true;
  b.angular_velocity = w0;
  b.velocity = {0.5, 0, 0};
  m.rigid.bodies.push_back(b);
  m.controls.end_time = 12;
  const double dt = 1e-4;
  m.controls.max_timestep = dt;
  m.finalize();
  Solver s(m);
  const Mat3 jb = diag(i1, i2, i3);
  const double e0 = 0.5 * (i1 * w0.x * w0.x + i2 * w0.y * w0.y + i3 * w0.z * w0.z);
  const Vec3 l0{i1 * w0.x, i2 * w0.y, i3 * w0.z};
  const double l2 = dot(l0, l0);
  ASSERT_GT(l2, 2 * e0 * i2);  // the case of the formulas below
  const double lambda = std::sqrt((i3 - i2) * (l2 - 2 * e0 * i1) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - i1) * (2 * e0 * i3 - l2) / ((i3 - i2) * (l2 - 2 * e0 * i1)));
  const double half_period = 2 * elliptic_k(k) / lambda;

  std::vector<double> flips;
  double prev_w2 = w0.y, prev_t = 0, max_dl = 0, max_de = 0;
  run_cycles(s, 120000, [&](const State& st) {
    const RigidBodyState& rb = st.bodies[0];
    const Vec3 wb = transpose_times(rb.rotation, rb.angular_velocity);
    const Vec3 l = angular_momentum(rb, jb);
    max_dl = std::max(max_dl, norm(l - l0) / norm(l0));
    max_de = std::max(max_de, std::abs(0.5 * dot(wb, jb * wb) - e0) / e0);
    if ((wb.y > 0) != (prev_w2 > 0))
      flips.push_back(prev_t + (st.time - prev_t) * prev_w2 / (prev_w2 - wb.y));
    prev_w2 = wb.y;
    prev_t = st.time;
  });
  // The published omega and rotation are those of t(n), interpolated at second order: the
  // momentum and energy errors are of order (|omega| dt)^2 = 2.5e-7.
  EXPECT_LT(max_dl, 1e-6);
  EXPECT_LT(max_de, 1e-6);
  ASSERT_GE(flips.size(), 3u) << "no intermediate-axis flip";
  RecordProperty("flip_interval_error",
                 fmt::format("{:.3e}", (flips[2] - flips[1]) / half_period - 1));
  RecordProperty("max_dL", fmt::format("{:.3e}", max_dl));
  RecordProperty("max_dE", fmt::format("{:.3e}", max_de));
  for (size_t i = 1; i < flips.size(); ++i)
    EXPECT_NEAR(flips[i] - flips[i - 1], half_period, 5e-3 * half_period) << "flip " << i;
  // The centre of gravity moves uniformly.
  EXPECT_NEAR(s.state().bodies[0].position.x, 0.1 + 0.5 * s.state().time, 1e-9);
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 1e-6);
}

// Large-amplitude pendulum: T = 4 sqrt(I_O / (m g L)) K(sin(theta0 / 2)) (any mechanics text,
// e.g. Landau & Lifshitz section 11, for a physical pendulum with I_O about the pivot).
TEST(Pendulum, LargeAmplitudePeriodMatchesEllipticIntegral) {
  const double theta0 = kPi / 2, len = 1.0, dt = 1e-4;
  const Model m = pendulum(theta0, len, dt, 6.0);
  Solver s(m);
  const double io = 1e-3 + 1.0 * len * len;
  const double period = 4 * std::sqrt(io / (1.0 * kG * len)) * elliptic_k(std::sin(theta0 / 2));
  std::vector<double> turns;
  double prev_w = 0, prev_t = 0, worst_balance = 0, min_fx = 0;
  const Channel* fx = nullptr;
  for (const auto& c : s.channels())
    if (c.name == "joint1_Fx") fx = &c;
  ASSERT_NE(fx, nullptr);
  run_cycles(s, 60000, [&](const State& st) {
    const double w = st.bodies[0].angular_velocity.z;
    if (st.cycle > 2 && (w > 0) != (prev_w > 0))
      turns.push_back(prev_t + (st.time - prev_t) * prev_w / (prev_w - w));
    prev_w = w;
    prev_t = st.time;
    min_fx = std::min(min_fx, fx->value(m, st));
    // Energy balance against the peak kinetic energy m g L (the ratio itself is 0/0 at the
    // turning points, where both the kinetic energy and gravity's work vanish).
    worst_balance = std::max(worst_balance, std::abs(st.energy.total() - st.energy.initial_total -
                                                     st.energy.external_work) /
                                                (kG * len));
  });
  ASSERT_GE(turns.size(), 4u);
  RecordProperty("period_error", fmt::format("{:.3e}", 2 * (turns[1] - turns[0]) / period - 1));
  for (size_t i = 1; i < turns.size(); ++i)
    EXPECT_NEAR(2 * (turns[i] - turns[i - 1]), period, 5e-3 * period) << "half swing " << i;
  // Gravity's work is booked as external work, with the step-average velocity as the solver books
  // loads; against the kinetic energy in its m v(n-1/2).v(n+1/2) / 2 form that leaves a bounded
  // first-order difference m a.v dt / 2 <= m g v_max dt / 2, v_max = sqrt(2 g L).
  EXPECT_LT(worst_balance, std::sqrt(2 * kG * len) * dt / len);
  // Arm tension at the bottom: m g + m L w^2 with w^2 = 2 m g L / I_O (energy), on the bob
  // towards the pivot (negative x of its own axes).
  EXPECT_NEAR(min_fx, -kG * (1 + 2 * len * len / io), 1e-3 * kG);
}

// A body hanging at rest: the joint carries its weight, m g upwards on the body.
TEST(Pendulum, HangingReactionEqualsWeight) {
  const Model m = pendulum(0.0, 0.5, 1e-4, 1.0);
  Solver s(m);
  run_cycles(s, 100);
  const auto& ch = s.channels();
  double fy = NAN, fx = NAN;
  for (const auto& c : ch) {
    if (c.name == "joint1_Fy") fy = c.value(m, s.state());
    if (c.name == "joint1_Fx") fx = c.value(m, s.state());
  }
  EXPECT_NEAR(fy, 1.0 * kG, 1e-9);
  EXPECT_NEAR(fx, 0.0, 1e-9);
  EXPECT_NEAR(s.state().bodies[0].position.y, -0.5, 1e-12);
}

// A part of rigid material sharing nodes with an elastic part, driven along x at 1 m/s by a
// translational joint: the shared nodes follow the body exactly and the elastic part is carried
// along (its mean displacement approaches the body's once the waves have crossed it).
TEST(Tied, RigidPartCarriesElasticSolidPart) {
  Model m = box_model({0.02, 0.02, 0.04}, 2, 2, 4, 1e7, 0.3, 1000);
  Material r = m.materials[0];
  r.id = 2;
  r.kind = MaterialKind::rigid;
  m.materials.push_back(r);
  Part p = m.parts[0];
  p.id = 2;
  p.material_id = 2;
  m.parts.push_back(p);
  for (size_t e = 0; e < m.hexes.size(); ++e)
    if (m.nodes.z[m.hexes.nodes[e][4]] <= 0.01 + 1e-12) m.hexes.part_id[e] = 2;
  JointDef j;
  j.kind = JointKind::translational;
  j.id = 7;
  j.body_a = 0;
  j.body_b = 2;  // the rigid part's body takes the part id
  j.axis = {1, 0, 0};
  j.point = {0.01, 0.01, 0.005};
  JointMotion mo;
  mo.dof = 2;
  mo.kind = JointMotionKind::velocity;
  mo.curve = add_curve(m, {0, 1}, {1, 1});
  j.motions.push_back(mo);
  m.rigid.joints.push_back(j);
  m.controls.end_time = 1;
  m.finalize();
  Solver s(m);
  ASSERT_EQ(s.state().hex_blocks.size(), 1u);  // only the elastic part has solid mechanics
  run_cycles(s, 2000);
  const State& st = s.state();
  const double ub = st.bodies[0].position.x - 0.01;
  EXPECT_NEAR(ub, st.time, 1e-12 * (1 + st.time));
  double top = 0;
  int ntop = 0;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const double ux = st.x[i] - m.nodes.x[i];
    if (m.nodes.z[i] <= 0.01 + 1e-12) {
      EXPECT_NEAR(ux, ub, 1e-12) << "node " << m.nodes.id[i];
    }
    if (m.nodes.z[i] >= 0.04 - 1e-12) {
      top += ux;
      ++ntop;
    }
  }
  ASSERT_GT(st.time, 10 * 0.04 / std::sqrt(1e7 / 1000));  // ten wave transits
  EXPECT_NEAR(top / ntop, ub, 0.05 * ub);
  EXPECT_NEAR(st.energy.ratio(), 1.0, 0.02);
}

// A nodal rigid body on the corner element of a shell plate, driven along x: the plate's far
// edge follows (the "rigid body tied to a shell part").
TEST(Tied, NodalRigidBodyCarriesShellPart) {
  Model m;
  const int nx = 5;
  for (int j = 0; j <= 1; ++j)
    for (int i = 0; i <= nx; ++i)
      m.nodes.add(static_cast<int64_t>(m.nodes.size()) + 1, 0.02 * i, 0, 0.02 * j);
  m.index_nodes();
  for (int i = 0; i < nx; ++i) {
    m.shells.id.push_back(i + 1);
    m.shells.part_id.push_back(1);
    m.shells.nodes.push_back({i, i + 1, nx + 2 + i, nx + 1 + i});
    m.shells.thickness.push_back({0, 0, 0, 0});
  }
  Material mat;
  mat.id = 1;
  mat.density = 7800;
  mat.youngs = 2e11;
  mat.poisson = 0.3;
  m.materials.push_back(mat);
  Section sec;
  sec.id = 1;
  sec.kind = SectionKind::shell;
  sec.element_formulation = 2;
  sec.thickness = 1e-3;
  m.sections.push_back(sec);
  Part part;
  part.id = 1;
  part.material_id = 1;
  part.section_id = 1;
  m.parts.push_back(part);
  RigidBodyDef b;
  b.id = 5;
  b.nodes = {0, 1, nx + 1, nx + 2};
  m.rigid.bodies.push_back(b);
  JointDef j;
  j.kind = JointKind::translational;
  j.body_a = 0;
  j.body_b = 5;
  j.axis = {1, 0, 0};
  j.point = {0.01, 0, 0.01};
  JointMotion mo;
  mo.dof = 2;
  mo.kind = JointMotionKind::velocity;
  mo.curve = add_curve(m, {0, 1}, {1, 1});
  j.motions.push_back(mo);
  m.rigid.joints.push_back(j);
  m.controls.end_time = 1;
  m.finalize();
  Solver s(m);
  run_cycles(s, 600);
  const State& st = s.state();
  const double ub = st.bodies[0].position.x - m.nodes.x[m.rigid.bodies[0].reference_node];
  EXPECT_NEAR(ub, st.time, 1e-12);
  for (int32_t i : {0, 1, nx + 1, nx + 2}) EXPECT_NEAR(st.x[i] - m.nodes.x[i], ub, 1e-12);
  const double far =
      0.5 * ((st.x[nx] - m.nodes.x[nx]) + (st.x[2 * nx + 1] - m.nodes.x[2 * nx + 1]));
  ASSERT_GT(st.time, 10 * 0.1 / 5000.0);  // ten wave transits of the plate
  EXPECT_NEAR(far, ub, 0.05 * ub);
}

namespace {
State threads_run(int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  static Model m = [] {
    Model mm = box_model({0.02, 0.02, 0.04}, 4, 4, 8, 1e7, 0.3, 1000);
    Material r = mm.materials[0];
    r.id = 2;
    r.kind = MaterialKind::rigid;
    mm.materials.push_back(r);
    Part p = mm.parts[0];
    p.id = 2;
    p.material_id = 2;
    mm.parts.push_back(p);
    for (size_t e = 0; e < mm.hexes.size(); ++e)
      if (mm.nodes.z[mm.hexes.nodes[e][4]] <= 0.005 + 1e-12) mm.hexes.part_id[e] = 2;
    JointDef j;
    j.kind = JointKind::revolute;
    j.body_a = 0;
    j.body_b = 2;
    j.axis = {0, 1, 0};
    j.point = {0, 0.01, 0};
    JointRestraint r2;
    r2.dof = 5;
    r2.stiffness = 50;
    r2.damping = 0.01;
    j.restraints.push_back(r2);
    mm.rigid.joints.push_back(j);
    InitialVelocity iv;
    iv.all = true;
    iv.angular_velocity = {0, 20, 0};
    mm.initial_velocities.push_back(iv);
    mm.controls.gravity = {0, 0, -kG};
    mm.finalize();
    return mm;
  }();
  Solver s(m);
  run_cycles(s, 300);
  return s.state();
}
}  // namespace

TEST(Threads, RigidModelOneAndTwoThreadsIdentical) {
  const State a = threads_run(1);
  const State b = threads_run(2);
#ifdef _OPENMP
  omp_set_num_threads(1);
#endif
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.vz.data(), b.vz.data(), a.vz.size() * sizeof(double)), 0);
  EXPECT_EQ(a.energy.kinetic, b.energy.kinetic);
  EXPECT_EQ(a.energy.internal, b.energy.internal);
  EXPECT_EQ(std::memcmp(&a.bodies[0].rotation, &b.bodies[0].rotation, sizeof(Mat3)), 0);
  EXPECT_GT(std::abs(a.bodies[0].angular_velocity.y), 1.0);  // it really turned
}
