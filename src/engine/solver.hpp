#pragma once
// The explicit solver: central differences with lumped mass. One call of cycle() is one time step;
// its body reads as the stages of the step (see solver.cpp).
#include <chrono>
#include <csignal>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "engine/state.hpp"

namespace legsim {

// A named scalar output sampled every cycle and resampled to the history interval.
struct Channel {
  std::string name;
  std::string unit;
  std::string convention;  // sign convention / frame, written into the output header
  std::function<double(const Model&, const State&)> value;
  int cfc = 0;  // SAE J211 class for channels_filtered.csv (0: raw only); set by the sensor layer
};

// Receives the run's outputs; the I/O layer implements it (files), tests implement it (memory).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Model&, const State&, const std::vector<Channel>&) {}
  virtual void on_history(const Model&, const State&, double /*t*/,
                          const std::vector<double>& /*values*/) {}
  virtual void on_energy(const Model&, const State&) {}
  virtual void on_field(const Model&, const State&) {}
  virtual void on_progress(const Model&, const State&, double /*wall_s*/) {}
  virtual void on_end(const Model&, const State&, double /*wall_s*/) {}
  virtual void on_interrupted(const Model& m, const State& s, double wall_s) {
    on_end(m, s, wall_s);
  }
};

struct FailureInfo {
  std::string what;  // nan | inverted_element | energy_ratio | timestep_collapse | added_mass
  std::string reason;
  double time = 0;
  int64_t cycle = 0;
  int64_t element = -1, node = -1, part = -1;
};

// Thrown out of run() when the run goes numerically wrong; outputs written so far stay valid.
class RunFailure : public NumericalFailure {
 public:
  explicit RunFailure(FailureInfo f) : NumericalFailure(f.reason), info(std::move(f)) {}
  FailureInfo info;
};

// The solid kernel's view of a material (its curves resolved) and of the state at t(n) (with the
// initial positions the total-Lagrangian foams need): what the solver and the mass scaling's
// first pass both hand to hex_forces.
HexMaterial hex_material(const Model& m, const Material& mat);
// "element 12 of part 3", "node 40", "joint 2", ...: what controls the current step.
std::string step_control_text(const State& s);
HexKernelArgs hex_kernel_args(const Model& m, const State& s);

struct RunOptions {
  double end_time = 0;  // 0: the model's
  int threads = 0;      // 0: OpenMP default
  // Set asynchronously (a signal handler): the run ends after the cycle in progress, its outputs
  // written as at the end time, and the observer told by on_interrupted instead of on_end.
  const volatile std::sig_atomic_t* stop_request = nullptr;
};

class Component;

class Solver {
 public:
  explicit Solver(const Model& model);
  ~Solver();
  const std::vector<std::unique_ptr<Component>>& components() const { return components_; }
  const State& state() const { return state_; }
  State& state() { return state_; }
  const std::vector<Channel>& channels() const { return channels_; }
  void add_channel(Channel c) { channels_.push_back(std::move(c)); }

  // Runs to the end time; throws RunFailure on numerical failure.
  void run(const RunOptions& opt, Observer& obs);
  // Advances one step (exposed for tests and benchmarks).
  void cycle();
  // Element forces and accelerations at the current state without advancing (set-up and tests).
  void compute_forces();

 private:
  void build_blocks();
  void compute_masses();
  void rebase_foam_references();
  void apply_initial_conditions();
  void add_default_channels();
  void add_derived_channels();
  void refresh_summary();
  void element_forces();
  void external_forces();
  void update_velocities();
  void stable_timestep();
  void sum_element_work();
  void check_energy();
  [[noreturn]] void fail(FailureInfo f);
  // Stage timing (State::stage_seconds): each call books the wall time since the last one to
  // its stage, so the calls sit at the ends of the stages. Components follow the fixed stages.
  enum Stage : size_t { stage_solids, stage_nodal, stage_outputs, stage_components };
  void lap(size_t stage) {
    const auto now = std::chrono::steady_clock::now();
    state_.stage_seconds[stage].second += std::chrono::duration<double>(now - lap_last_).count();
    lap_last_ = now;
  }

  const Model& model_;
  State state_;
  std::vector<Channel> channels_;
  std::vector<HexMaterial> hex_materials_;
  struct HexTask {
    size_t block, begin, end;
  };
  std::vector<HexTask> hex_tasks_;                // the element loop's work items (solver.cpp)
  std::vector<int64_t> hex_task_inverted_;        // per task: its first inverted element, -1 none
  std::vector<double> vpre_x_, vpre_y_, vpre_z_;  // scratch: velocities before constraints
  std::vector<double> vold_x_, vold_y_, vold_z_;  // scratch: velocities at t(n-1/2)
  std::vector<double> energy_scratch_;
  std::vector<double> old_wx_, old_wy_, old_wz_;
  std::vector<std::unique_ptr<Component>> components_;
  bool forces_ready_ = false;
  double energy_peak_ = 0;  // largest energy scale of the run so far (check_energy)
  std::chrono::steady_clock::time_point lap_last_ = std::chrono::steady_clock::now();
};

}  // namespace legsim
