#pragma once
// Amplitude spectra of channels, to find vibrations in a result (the thesis's non-physical
// oscillations of about 8 ms period in UVa signals and 5 ms in TRL signals: model-spec.md
// section 10). A Hann-windowed discrete Fourier transform of the uniformly resampled, mean-free
// signal (Harris, "On the use of windows for harmonic analysis with the discrete Fourier
// transform", Proc. IEEE 66, 1978), zero-padded to a power of two for a radix-2 FFT.
#include <vector>

namespace legsim::signal {

struct Spectrum {
  std::vector<double> f;          // Hz, 0 .. Nyquist
  std::vector<double> amplitude;  // single-sided amplitude of a sine, in the channel's unit
  double resolution = 0;          // Hz per bin of the unpadded record (1 / record length)
};

// Spectrum of (t, x) over [t0, t1] (the whole record when t1 <= t0), resampled at `rate`
// samples per second (0: from the median sample spacing). The amplitude of a steady sine is
// recovered at its frequency (Hann coherent gain corrected). Throws std::invalid_argument for
// fewer than 8 samples in the window or a bad time axis.
Spectrum amplitude_spectrum(const std::vector<double>& t, const std::vector<double>& x,
                            double t0 = 0, double t1 = 0, double rate = 0);

struct SpectralPeak {
  double f = 0, amplitude = 0;
};

// The largest local maxima of the spectrum above f_min, strongest first, at most n of them;
// the frequency of each is refined by a parabola through the peak bin and its neighbours.
std::vector<SpectralPeak> spectral_peaks(const Spectrum& s, int n, double f_min);

}  // namespace legsim::signal
