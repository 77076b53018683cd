#pragma once
// Writes a run's result folder (docs/output-format.md): summary.json, channels.csv, energy.csv,
// fields/result.pvd with one .vtu per state. Every file is valid at every moment of the run: the
// CSV files are appended and flushed line by line, the others are replaced atomically.
#include <array>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/solver.hpp"

namespace legsim {

struct WriterOptions {
  std::string out_dir;
  std::string input;
  bool quiet = false;
  bool fields = true;
  int threads = 1;
};

class ResultWriter : public Observer {
 public:
  explicit ResultWriter(WriterOptions opt);
  void on_start(const Model&, const State&, const std::vector<Channel>&) override;
  void on_history(const Model&, const State&, double t, const std::vector<double>& values) override;
  void on_energy(const Model&, const State&) override;
  void on_field(const Model&, const State&) override;
  void on_progress(const Model&, const State&, double wall_s) override;
  void on_end(const Model&, const State&, double wall_s) override;
  // Stopped on request before the end time: the outputs of an ended run, status "interrupted".
  void on_interrupted(const Model&, const State&, double wall_s) override;
  // Records the failure in summary.json (status "failed") and writes the last state's fields.
  void on_failure(const Model&, const State&, const FailureInfo&, double wall_s);
  const nlohmann::json& summary() const { return summary_; }

 private:
  void update_peaks(const Model&, const State&);
  // One element's running peaks (cell k of the .vtu): von Mises, principal stresses, pressure
  // with their times, and the effective plastic strain.
  void track_peaks(size_t k, const double st[6], double ep, double t);
  void write_summary(const Model&, const State&, const std::string& status, double wall_s);
  void finish(const Model&, const State&, const char* status, double wall_s);
  void progress_line(const State&, double wall_s, bool final);
  void stage_line(const State&) const;

  WriterOptions opt_;
  std::ofstream channels_, energy_;
  std::vector<Channel> channel_defs_;
  std::vector<double> ch_min_, ch_max_, ch_tmin_, ch_tmax_;
  // Histories of the channels with a CFC class, for channels_filtered.csv at the end.
  std::vector<size_t> filtered_;
  std::vector<double> filtered_t_;
  std::vector<std::vector<double>> filtered_v_;
  double output_rate_ = 0;
  // The filtered channels' peaks (min, t_min, max, t_max), in the order of filtered_, for the
  // summary: a test's reported peak is a filtered one (SAE J211).
  std::vector<std::array<double, 4>> filtered_peaks_;
  void write_filtered();
  std::vector<std::pair<double, std::string>> states_;
  // Running peaks per hexahedron (all blocks concatenated).
  std::vector<double> pk_vm_, pk_tvm_, pk_s1_, pk_ts1_, pk_s3_, pk_ts3_, pk_p_, pk_tp_, pk_ep_;
  nlohmann::json summary_;
  double end_time_ = 0;
  bool tty_ = false;
  double last_line_wall_ = -1e9;
  double last_energy_time_ = -1.0;
};

// Stress measures of a symmetric tensor in Voigt order xx yy zz xy yz zx.
void principal_stresses(const double s[6], double out[3]);  // sorted s1 >= s2 >= s3

}  // namespace legsim
