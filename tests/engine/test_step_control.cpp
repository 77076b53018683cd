// What the run says sets its step (State::dt_control, step_control_text, the collapse diagnosis):
// the element, node or interface that controls the step, by user id, with its part.
#include <gtest/gtest.h>

#include <string>

#include "engine/solver.hpp"
#include "model_builder.hpp"

using namespace legsim;

namespace {

// Two hexahedra side by side along x with user ids 11 and 12: the first 10 mm wide in part 1,
// the second thinner (width w) in part 7, so its step (its smallest height over the wave speed)
// is the model's at first.
Model two_parts(double w) {
  Model m = test::box_model({0.02, 0.01, 0.01}, 2, 1, 1, 10e9, 0.3, 1000);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes.x[i] > 0.015) m.nodes.x[i] = 0.01 + w;
  m.hexes.id = {11, 12};
  m.hexes.part_id = {1, 7};
  Part p = m.parts[0];
  p.id = 7;
  p.name = "thin";
  m.parts.push_back(p);
  m.index_nodes();
  return m;
}

}  // namespace

TEST(StepControl, NamesTheSmallestElementByUserIdWithItsPart) {
  Model m = two_parts(0.002);
  m.finalize();
  Solver s(m);
  s.compute_forces();
  const State& st = s.state();
  EXPECT_STREQ(st.dt_control.what, "element");
  EXPECT_EQ(st.dt_control.id, 12);
  EXPECT_EQ(st.dt_control.part, 7);
  EXPECT_EQ(step_control_text(st), "element 12 of part 7");
  // The scale factor applies to the controller's own limit: the step is 0.9 of it.
  EXPECT_DOUBLE_EQ(st.dt, m.controls.timestep_scale * st.dt_control.dt);
  EXPECT_EQ(st.dt_min_control.id, 12);
}

// A crushed element drives the step below min_timestep_ratio of the initial one: the run stops
// with "timestep_collapse" and names that element and its part, in the record and in the text,
// although another element set the initial step.
TEST(StepControl, CollapseNamesTheCrushedElement) {
  Model m = two_parts(0.008);
  test::fix_where(m, dof_x, [](double x, double, double) { return x < 1e-9; });
  // The thick element's far face (x = 10 mm) and the thin element with it move towards x = 0.
  test::push_where(m, 0, -5.0, [](double x, double, double) { return x > 0.005; });
  m.controls.min_timestep_ratio = 0.7;
  m.finalize();
  Solver s(m);
  s.compute_forces();
  EXPECT_EQ(s.state().dt_control.id, 12);
  const double t_end = 0.006 / 5;  // 60 % crushed; 30 % thinner than the thin one at 0.88 ms
  try {
    while (s.state().time < t_end) s.cycle();
    FAIL() << "expected a RunFailure";
  } catch (const RunFailure& f) {
    EXPECT_EQ(f.info.what, "timestep_collapse");
    EXPECT_EQ(f.info.element, 11);
    EXPECT_EQ(f.info.part, 1);
    EXPECT_NE(f.info.reason.find("controlled by element 11 of part 1"), std::string::npos)
        << f.info.reason;
  }
}
