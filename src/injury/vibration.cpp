#include "injury/vibration.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "signal/spectrum.hpp"

namespace legsim::injury {

namespace {

constexpr const char* kChannels[] = {"tibia_Fx", "tibia_Fy", "tibia_Mx", "tibia_My"};
constexpr double kMinFrequency = 20.0;  // Hz: below, the impact pulse itself

double amplitude_at(const signal::Spectrum& s, double f) {
  double best = 0;
  for (size_t k = 0; k < s.f.size(); ++k)
    if (std::abs(s.f[k] - f) <= s.resolution) best = std::max(best, s.amplitude[k]);
  return best;
}

}  // namespace

nlohmann::json tibia_spectra(const ChannelTable& t) {
  nlohmann::json out = nlohmann::json::object();
  for (const char* name : kChannels) {
    const Channel* c = t.find(name);
    if (!c || c->values.size() < 8) continue;
    const signal::Spectrum s = signal::amplitude_spectrum(t.time, c->values);
    nlohmann::json peaks = nlohmann::json::array();
    for (const auto& p : signal::spectral_peaks(s, 3, kMinFrequency))
      peaks.push_back({{"f_Hz", p.f}, {"amplitude", p.amplitude}});
    const auto [lo, hi] = std::minmax_element(c->values.begin(), c->values.end());
    out[name] = {{"unit", c->unit},
                 {"range", *hi - *lo},
                 {"peaks", peaks},
                 {"amplitude_125Hz", amplitude_at(s, 125.0)},
                 {"amplitude_200Hz", amplitude_at(s, 200.0)},
                 {"resolution_Hz", s.resolution}};
  }
  return out;
}

void write_spectra_csv(const ChannelTable& t, const std::string& dir) {
  std::vector<std::string> names;
  std::vector<signal::Spectrum> spectra;
  for (const char* name : kChannels) {
    const Channel* c = t.find(name);
    if (!c || c->values.size() < 8) continue;
    names.push_back(fmt::format("{} [{}]", name, c->unit));
    spectra.push_back(signal::amplitude_spectrum(t.time, c->values));
  }
  if (spectra.empty()) return;
  const std::string path = (std::filesystem::path(dir) / "spectra.csv").string();
  std::ofstream f(path);
  if (!f) throw InputError(SourceLocation{path, 0, 0}, "cannot write file");
  f << "\"f [Hz]\"";
  for (const auto& n : names) f << ",\"" << n << "\"";
  f << "\n";
  // Up to 2 kHz: the CFC 600 channels carry nothing of interest above.
  for (size_t k = 0; k < spectra[0].f.size() && spectra[0].f[k] <= 2000.0; ++k) {
    f << fmt::format("{:.6g}", spectra[0].f[k]);
    for (const auto& s : spectra)
      f << fmt::format(",{:.6e}", k < s.amplitude.size() ? s.amplitude[k] : 0.0);
    f << "\n";
  }
  if (!f) throw InputError(SourceLocation{path, 0, 0}, "write failed");
}

}  // namespace legsim::injury
