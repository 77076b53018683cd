#include "signal/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "core/constants.hpp"
#include "signal/resample.hpp"

namespace legsim::signal {

namespace {

// In-place iterative radix-2 Cooley-Tukey transform; a.size() is a power of two.
void fft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const double ang = -2.0 * constants::pi / static_cast<double>(len);
    for (size_t i = 0; i < n; i += len)
      for (size_t k = 0; k < len / 2; ++k) {
        // Twiddles from the angle directly rather than by repeated multiplication, which
        // accumulates round-off over long records.
        const std::complex<double> w(std::cos(ang * k), std::sin(ang * k));
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
  }
}

}  // namespace

Spectrum amplitude_spectrum(const std::vector<double>& t, const std::vector<double>& x, double t0,
                            double t1, double rate) {
  if (t.size() != x.size()) throw std::invalid_argument("spectrum: time and value counts differ");
  std::vector<double> tw, xw;
  for (size_t i = 0; i < t.size(); ++i)
    if (t1 <= t0 || (t[i] >= t0 && t[i] <= t1)) {
      tw.push_back(t[i]);
      xw.push_back(x[i]);
    }
  if (tw.size() < 8) throw std::invalid_argument("spectrum: fewer than 8 samples in the window");
  if (!(rate > 0)) {
    std::vector<double> d;
    for (size_t i = 1; i < tw.size(); ++i) d.push_back(tw[i] - tw[i - 1]);
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    if (!(d[d.size() / 2] > 0))
      throw std::invalid_argument("spectrum: the time axis does not increase");
    rate = 1.0 / d[d.size() / 2];
  }
  const Sampled u = resample(tw, xw, rate);
  const size_t n = u.x.size();
  double mean = 0;
  for (double v : u.x) mean += v;
  mean /= static_cast<double>(n);
  size_t np = 1;
  while (np < n) np <<= 1;
  std::vector<std::complex<double>> a(np, 0.0);
  double wsum = 0;
  for (size_t i = 0; i < n; ++i) {
    const double w =
        n > 1 ? 0.5 - 0.5 * std::cos(2.0 * constants::pi * i / static_cast<double>(n - 1)) : 1.0;
    wsum += w;
    a[i] = w * (u.x[i] - mean);
  }
  fft(a);
  Spectrum s;
  s.resolution = rate / static_cast<double>(n);
  for (size_t k = 0; k <= np / 2; ++k) {
    s.f.push_back(rate * static_cast<double>(k) / static_cast<double>(np));
    // Single-sided: twice the bin magnitude over the window's sum (its coherent gain times n).
    s.amplitude.push_back((k == 0 ? 1.0 : 2.0) * std::abs(a[k]) / wsum);
  }
  return s;
}

std::vector<SpectralPeak> spectral_peaks(const Spectrum& s, int n, double f_min) {
  std::vector<SpectralPeak> out;
  for (size_t k = 1; k + 1 < s.f.size(); ++k) {
    if (s.f[k] < f_min) continue;
    const double a0 = s.amplitude[k - 1], a1 = s.amplitude[k], a2 = s.amplitude[k + 1];
    if (!(a1 > a0 && a1 >= a2)) continue;
    // Vertex of the parabola through the three bins.
    const double den = a0 - 2 * a1 + a2;
    const double d = den != 0 ? 0.5 * (a0 - a2) / den : 0.0;
    const double df = s.f[k + 1] - s.f[k];
    out.push_back({s.f[k] + d * df, a1 - 0.25 * (a0 - a2) * d});
  }
  std::sort(out.begin(), out.end(),
            [](const SpectralPeak& p, const SpectralPeak& q) { return p.amplitude > q.amplitude; });
  if (static_cast<int>(out.size()) > n) out.resize(static_cast<size_t>(std::max(n, 0)));
  return out;
}

}  // namespace legsim::signal
