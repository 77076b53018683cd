#pragma once
// Vibration check of a result: amplitude spectra of the tibia load-cell shear forces and bending
// moments, the signals the thesis's non-physical oscillations spoiled (periods of about 8 ms in
// the UVa signals and 5 ms in the TRL signals, model-spec.md section 10).
#include <nlohmann/json.hpp>
#include <string>

#include "injury/result_reader.hpp"

namespace legsim::injury {

// For each of tibia_Fx, tibia_Fy, tibia_Mx, tibia_My in the table (raw channels.csv, before the
// CFC filters, so that the filter does not hide what the model does): the three strongest
// spectral peaks above 20 Hz, the peak-to-peak range of the signal, and the amplitude at the
// thesis's 125 Hz and 200 Hz. Channels that are absent are skipped; an empty object when none is.
nlohmann::json tibia_spectra(const ChannelTable& t);

// Writes <dir>/spectra.csv (frequency [Hz], then one amplitude column per channel) from the same
// spectra; nothing when the result has none of the channels.
void write_spectra_csv(const ChannelTable& t, const std::string& dir);

}  // namespace legsim::injury
