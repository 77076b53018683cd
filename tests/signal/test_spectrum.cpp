// Amplitude spectra (signal/spectrum.hpp): the vibrations a result is checked for.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "signal/spectrum.hpp"

using namespace legsim::signal;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

// Two sines on a record of 100 ms sampled every 20 us (the leg runs' history interval), plus an
// offset: the peaks sit at the sines' frequencies (within a tenth of the 10 Hz record resolution,
// after the parabolic refinement) with their amplitudes (within the Hann window's scalloping loss
// of at most 15 % between bins: Harris 1978, Table 1), and the offset does not show.
TEST(Spectrum, TwoSinesGiveTheirFrequenciesAndAmplitudes) {
  std::vector<double> t, x;
  for (int i = 0; i <= 5000; ++i) {
    const double ti = i * 2e-5;
    t.push_back(ti);
    x.push_back(40.0 + 100.0 * std::sin(2 * kPi * 125.0 * ti) +
                30.0 * std::sin(2 * kPi * 400.0 * ti + 0.3));
  }
  const Spectrum s = amplitude_spectrum(t, x);
  const auto peaks = spectral_peaks(s, 2, 5.0);
  ASSERT_EQ(peaks.size(), 2u);
  EXPECT_NEAR(peaks[0].f, 125.0, 1.0);
  EXPECT_NEAR(peaks[1].f, 400.0, 1.0);
  EXPECT_NEAR(peaks[0].amplitude, 100.0, 15.0);
  EXPECT_NEAR(peaks[1].amplitude, 30.0, 4.5);
  EXPECT_NEAR(s.resolution, 10.0, 0.01);
  EXPECT_LT(s.amplitude[0], 4.0);  // mean removed (it would read 40; 12.5 periods leave a little)
}

// The 8 ms period of the thesis's UVa vibration is 125 Hz: found within a window of a longer,
// non-uniformly sampled record.
TEST(Spectrum, WindowAndNonUniformSampling) {
  std::vector<double> t, x;
  double ti = 0;
  for (int i = 0; ti < 0.3; ++i) {
    t.push_back(ti);
    x.push_back(ti < 0.1 ? 0.0 : 50.0 * std::sin(2 * kPi * (ti - 0.1) / 8e-3));
    ti += i % 2 ? 1.5e-5 : 2.5e-5;
  }
  const auto peaks = spectral_peaks(amplitude_spectrum(t, x, 0.1, 0.3), 1, 5.0);
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(1.0 / peaks[0].f, 8e-3, 1e-4);
}

TEST(Spectrum, TooFewSamplesIsAnError) {
  EXPECT_THROW(amplitude_spectrum({0, 1, 2}, {0, 1, 0}), std::invalid_argument);
  EXPECT_THROW(amplitude_spectrum({0, 1}, {0, 1, 0}), std::invalid_argument);
}
