#pragma once
#include <cstdint>

namespace legsim {

// The largest stable step a component allows (before the scale factor), and what sets it, so a
// run can say which element, node, joint or interface controls its step.
struct StepLimit {
  double dt = 1e30;
  const char* what = "";  // "element", "node", "joint", "interface", "body"
  int64_t id = -1;        // user id of that entity
  int64_t part = -1;      // user id of its part, -1 where it has none
};

}  // namespace legsim
