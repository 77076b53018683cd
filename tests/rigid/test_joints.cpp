// Joints: constraint violation bounds, prescribed motion, restraints (spring, stops, friction)
// against closed forms, and the kinematics each joint type allows.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <cmath>

#include "engine/component.hpp"
#include "rigid/rotation.hpp"
#include "rigid_builder.hpp"

using namespace legsim;
using namespace legsim::test;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;

double summary_value(const Solver& s, const Model& m, const std::string& key) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& c : s.components()) c->summarize(m, s.state(), out);
  for (const auto& [k, v] : out)
    if (k == key) return v;
  ADD_FAILURE() << "no summary item " << key;
  return NAN;
}

double channel(const Solver& s, const Model& m, const std::string& name) {
  for (const auto& c : s.channels())
    if (c.name == name) return c.value(m, s.state());
  ADD_FAILURE() << "no channel " << name;
  return NAN;
}

JointDef joint(JointKind k, int64_t a, int64_t b, Vec3 point, Vec3 axis, Vec3 axis2 = {1, 0, 0}) {
  JointDef j;
  j.id = 1;
  j.kind = k;
  j.body_a = a;
  j.body_b = b;
  j.point = point;
  j.axis = axis;
  j.axis2 = axis2;
  return j;
}

Mat3 tilted_inertia() {
  // Principal moments 0.02, 0.03, 0.04 kg m^2 about axes turned away from the joint axis, so
  // the gyroscopic moments load the rotational constraints.
  const Mat3 r = rigid::to_matrix(rigid::exp_map({0.3, -0.5, 0.2}));
  return r * diag(0.02, 0.03, 0.04) * transpose(r);
}
}  // namespace

// 10^5 cycles of a pendulum swinging through 180 degrees about a tilted axis, with a body whose
// principal axes are not the joint's: the velocity-level projection leaves a second-order
// violation per step, bounded by |r| (omega_max dt)^2 in position and (omega_max dt)^2 in angle.
TEST(Revolute, ViolationStaysBelowSecondOrderBoundOver1e5Cycles) {
  Model m;
  const Vec3 axis = normalized(Vec3{0, 0.3, 1});
  const double len = 0.8, dt = 1e-4;
  m.rigid.bodies.push_back(direct_body(1, 2.0, {len, 0, 0}, tilted_inertia()));
  m.rigid.joints.push_back(joint(JointKind::revolute, 0, 1, {0, 0, 0}, axis));
  m.controls.gravity = {0, -kG, 0};
  m.controls.end_time = 20;
  m.controls.max_timestep = dt;
  m.finalize();
  Solver s(m);
  double wmax = 0;
  run_cycles(s, 100000,
             [&](const State& st) { wmax = std::max(wmax, norm(st.bodies[0].angular_velocity)); });
  ASSERT_GT(wmax, 2.0);  // it swung
  const double bound = (wmax * dt) * (wmax * dt);
  RecordProperty("max_violation_m",
                 fmt::format("{:.3e}", summary_value(s, m, "joint_max_violation_m")));
  RecordProperty("max_violation_rad",
                 fmt::format("{:.3e}", summary_value(s, m, "joint_max_violation_rad")));
  RecordProperty("bound_rad", fmt::format("{:.3e}", bound));
  EXPECT_LT(summary_value(s, m, "joint_max_violation_m"), len * bound);
  EXPECT_LT(summary_value(s, m, "joint_max_violation_rad"), bound);
  EXPECT_GT(summary_value(s, m, "joint_max_violation_m"), 0.0);  // measured, not skipped
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 1e-3);
}

// Prescribed displacement along a translational joint is followed exactly, whatever the side
// load; the joint carries the load (Newton: F = m (a - g) on the body).
TEST(Translational, PrescribedDisplacementFollowedExactly) {
  Model m;
  const Vec3 axis = normalized(Vec3{1, 2, 2});
  m.rigid.bodies.push_back(direct_body(3, 1.5, {0.1, 0.2, 0.3}, diag(0.01, 0.02, 0.015)));
  JointDef j = joint(JointKind::translational, 0, 3, {0.1, 0.2, 0.3}, axis);
  JointMotion mo;
  mo.dof = 2;
  mo.kind = JointMotionKind::displacement;
  // d(t) = 0.05 (1 - cos(2 pi t / 0.2)), tabulated every 5 ms, then held.
  std::vector<double> tx, dx;
  for (int k = 0; k <= 40; ++k) {
    tx.push_back(0.005 * k);
    dx.push_back(0.05 * (1 - std::cos(2 * kPi * tx.back() / 0.2)));
  }
  tx.push_back(1.0);
  dx.push_back(0.0);
  mo.curve = add_curve(m, tx, dx);
  j.motions.push_back(mo);
  j.output_frame = JointFrame::global;
  m.rigid.joints.push_back(j);
  m.controls.gravity = {0, 0, -kG};
  // Driven to rest twice: the energy ratio is 0/0 there, so its check is not this test's subject.
  m.controls.energy_ratio_min = -1e9;
  m.controls.energy_ratio_max = 1e9;
  m.controls.end_time = 0.3;
  m.controls.max_timestep = 1e-4;
  m.finalize();
  Solver s(m);
  const Curve& c = m.curves[0];
  double worst = 0, worst_perp = 0;
  run_cycles(s, 2999, [&](const State& st) {
    const Vec3 d = st.bodies[0].position - Vec3{0.1, 0.2, 0.3};
    worst = std::max(worst, std::abs(dot(d, axis) - c.eval(st.time)));
    worst_perp = std::max(worst_perp, norm(d - dot(d, axis) * axis));
  });
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(worst_perp, 1e-13);
  // After t = 0.2 the curve holds d = 0, so the body is at rest at the end:
  // the joint, constraint and drive together, holds the weight, m g upwards on the body.
  EXPECT_NEAR(channel(s, m, "joint1_Fz"), 1.5 * kG, 1e-6);
  EXPECT_NEAR(channel(s, m, "joint1_Fx"), 0.0, 1e-6);
  EXPECT_NEAR(channel(s, m, "joint1_Fy"), 0.0, 1e-6);
}

// A rotational spring on a revolute joint: the body oscillates at omega = sqrt(k / I_axis)
// (simple harmonic motion); I_axis = n . J n about the joint through the CG.
TEST(Restraint, RotationalSpringOscillatesAtSqrtKOverI) {
  Model m;
  const Mat3 jt = tilted_inertia();
  const Vec3 axis{0, 0, 1};
  RigidBodyDef b = direct_body(1, 1.0, {0, 0, 0}, jt);
  b.given_velocity = true;
  b.angular_velocity = {0, 0, 0.05};
  m.rigid.bodies.push_back(b);
  JointDef j = joint(JointKind::revolute, 0, 1, {0, 0, 0}, axis);
  JointRestraint r;
  r.dof = 5;
  r.stiffness = 2.0;  // N m / rad
  j.restraints.push_back(r);
  m.rigid.joints.push_back(j);
  m.controls.end_time = 10;
  m.controls.max_timestep = 1e-4;
  m.finalize();
  Solver s(m);
  const double period = 2 * kPi * std::sqrt(dot(axis, jt * axis) / 2.0);
  std::vector<double> up;
  double prev = 0, prev_t = 0;
  run_cycles(s, 40000, [&](const State& st) {
    const double q = channel(s, m, "joint1_angle");
    if (st.cycle > 1 && prev < 0 && q >= 0)
      up.push_back(prev_t + (st.time - prev_t) * prev / (prev - q));
    prev = q;
    prev_t = st.time;
  });
  ASSERT_GE(up.size(), 2u);
  for (size_t i = 1; i < up.size(); ++i) EXPECT_NEAR(up[i] - up[i - 1], period, 1e-3 * period);
  // Spring energy is internal energy: the total is conserved.
  EXPECT_NEAR(s.state().energy.ratio(), 1.0, 1e-4);
  EXPECT_GT(s.state().energy.internal, 0.0);
}

// A stop: kinetic energy 0.5 I w0^2 is stored in the stop spring, so the angle peaks at
// stop + w0 sqrt(I / k_stop).
TEST(Restraint, StopLimitsTheAngle) {
  Model m;
  const double ia = 0.03;
  RigidBodyDef b = direct_body(1, 1.0, {0, 0, 0}, diag(0.02, 0.025, ia));
  b.given_velocity = true;
  b.angular_velocity = {0, 0, 2.0};
  m.rigid.bodies.push_back(b);
  JointDef j = joint(JointKind::revolute, 0, 1, {0, 0, 0}, {0, 0, 1});
  JointRestraint r;
  r.dof = 5;
  r.stop_min = -0.1;
  r.stop_max = 0.1;
  r.stop_stiffness = 300;
  j.restraints.push_back(r);
  m.rigid.joints.push_back(j);
  m.controls.end_time = 1;
  m.controls.max_timestep = 1e-5;
  m.finalize();
  Solver s(m);
  double qmax = 0;
  run_cycles(s, 20000, [&](const State&) { qmax = std::max(qmax, channel(s, m, "joint1_angle")); });
  EXPECT_NEAR(qmax, 0.1 + 2.0 * std::sqrt(ia / 300), 1e-3);
}

// Coulomb friction on a revolute joint: constant deceleration T_f / I, the body stops at
// t = I w0 / T_f and then stays stopped.
TEST(Restraint, FrictionStopsTheBodyAtTheCoulombTime) {
  Model m;
  const double ia = 0.05, tf = 0.2, w0 = 3.0;
  RigidBodyDef b = direct_body(1, 1.0, {0, 0, 0}, diag(0.04, 0.045, ia));
  b.given_velocity = true;
  b.angular_velocity = {0, 0, w0};
  m.rigid.bodies.push_back(b);
  JointDef j = joint(JointKind::revolute, 0, 1, {0, 0, 0}, {0, 0, 1});
  JointRestraint r;
  r.dof = 5;
  r.friction = tf;
  j.restraints.push_back(r);
  m.rigid.joints.push_back(j);
  m.controls.end_time = 2;
  m.controls.max_timestep = 1e-4;
  m.finalize();
  Solver s(m);
  double t_stop = -1;
  run_cycles(s, 12000, [&](const State& st) {
    if (t_stop < 0 && st.bodies[0].angular_velocity.z < 1e-6) t_stop = st.time;
  });
  EXPECT_NEAR(t_stop, ia * w0 / tf, 1e-3);
  EXPECT_LT(std::abs(s.state().bodies[0].angular_velocity.z), 1e-9);
  // The kinetic energy went into friction dissipation (damping energy).
  EXPECT_NEAR(s.state().energy.damping, 0.5 * ia * w0 * w0, 1e-3 * 0.5 * ia * w0 * w0);
}

// What each joint lets through: two bodies, A spinning and translating, B attached.
TEST(JointKinds, EachJointKeepsItsConstraintsAndFreesTheRest) {
  struct Case {
    JointKind kind;
    bool keeps_distance, keeps_axis, keeps_all_rotation;
  };
  for (const Case c :
       {Case{JointKind::spherical, true, false, false}, Case{JointKind::locked, true, true, true},
        Case{JointKind::universal, true, false, false},
        Case{JointKind::cylindrical, false, true, false},
        Case{JointKind::translational, false, true, true},
        Case{JointKind::revolute, true, true, false}}) {
    Model m;
    RigidBodyDef a = direct_body(1, 1.0, {0, 0, 0}, diag(0.01, 0.012, 0.014));
    RigidBodyDef b = direct_body(2, 0.5, {0.2, 0.05, 0}, diag(0.004, 0.005, 0.006));
    a.given_velocity = b.given_velocity = true;
    b.velocity = {0.3, -0.2, 0.4};
    b.angular_velocity = {1.0, -2.0, 3.0};
    m.rigid.bodies.push_back(a);
    m.rigid.bodies.push_back(b);
    m.rigid.joints.push_back(joint(c.kind, 1, 2, {0.1, 0, 0}, {0, 0, 1}, {1, 0, 0}));
    m.controls.end_time = 1;
    m.controls.max_timestep = 1e-4;
    m.finalize();
    Solver s(m);
    run_cycles(s, 3000);
    const State& st = s.state();
    const Mat3 ra = st.bodies[0].rotation, rb = st.bodies[1].rotation;
    const Vec3 pa = st.bodies[0].position + ra * Vec3{0.1, 0, 0};
    const Vec3 pb = st.bodies[1].position + rb * Vec3{-0.1, -0.05, 0};
    const Vec3 za = ra * Vec3{0, 0, 1}, zb = rb * Vec3{0, 0, 1};
    const char* name = to_string(c.kind);
    const double dist = norm(pb - pa), tilt = norm(cross(za, zb));
    const double rel_angle = norm(rigid::log_map(rigid::from_matrix(transpose(ra) * rb)));
    EXPECT_EQ(dist < 1e-6, c.keeps_distance) << name << " distance " << dist;
    EXPECT_EQ(tilt < 1e-6, c.keeps_axis) << name << " axis tilt " << tilt;
    EXPECT_EQ(rel_angle < 1e-6, c.keeps_all_rotation) << name << " relative rotation " << rel_angle;
    if (!c.keeps_distance) {
      EXPECT_GT(dist, 1e-3) << name;
    }
    if (!c.keeps_axis) {
      EXPECT_GT(tilt, 1e-3) << name;
    }
    if (c.kind == JointKind::universal) {
      EXPECT_LT(std::abs(dot(za, rb * Vec3{1, 0, 0})), 1e-6) << name;
    }
    if (c.kind == JointKind::translational || c.kind == JointKind::cylindrical) {
      // Slides only along A's z axis.
      const Vec3 d = transpose_times(ra, pb - pa);
      EXPECT_LT(std::hypot(d.x, d.y), 1e-6) << name;
      EXPECT_GT(std::abs(d.z), 1e-3) << name;
    }
    // Momentum of the pair is conserved: the joint forces are internal.
    const Vec3 p = 1.0 * st.bodies[0].velocity + 0.5 * st.bodies[1].velocity;
    EXPECT_LT(norm(p - 0.5 * Vec3{0.3, -0.2, 0.4}), 1e-9) << name;
    EXPECT_NEAR(st.energy.ratio(), 1.0, 1e-2) << name;
  }
}
