// Vibration check of the tibia load cell (injury/vibration.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "injury/vibration.hpp"

using namespace legsim::injury;

// An 8 ms oscillation (the thesis's UVa vibration, model-spec.md section 10) on tibia_Fx over a
// slow pulse: the strongest peak above 20 Hz is at 125 Hz with about its amplitude; the moment
// channel without vibration shows none there; an absent channel is skipped.
TEST(Vibration, TibiaSpectraFindTheThesisOscillation) {
  ChannelTable t;
  Channel fx{"tibia_Fx", "N", {}}, my{"tibia_My", "N m", {}};
  const double pi = 3.14159265358979323846;
  for (int i = 0; i <= 5000; ++i) {
    const double ti = i * 2e-5;
    t.time.push_back(ti);
    const double pulse = 2000.0 * std::pow(std::sin(pi * ti / 0.1), 2);
    fx.values.push_back(0.05 * pulse + 80.0 * std::sin(2 * pi * 125.0 * ti));
    my.values.push_back(0.01 * pulse);
  }
  t.channels = {fx, my};
  const auto j = tibia_spectra(t);
  ASSERT_TRUE(j.contains("tibia_Fx"));
  ASSERT_TRUE(j.contains("tibia_My"));
  EXPECT_FALSE(j.contains("tibia_Fy"));
  const auto& p = j["tibia_Fx"]["peaks"];
  ASSERT_GE(p.size(), 1u);
  EXPECT_NEAR(p[0]["f_Hz"].get<double>(), 125.0, 1.0);
  EXPECT_NEAR(j["tibia_Fx"]["amplitude_125Hz"].get<double>(), 80.0, 12.0);
  EXPECT_LT(j["tibia_My"]["amplitude_125Hz"].get<double>(), 0.05);
}
