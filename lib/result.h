// Simulation results kept in memory for the API and written as CSV (header: full names with units).
#pragma once

#include <string>
#include <vector>

#include "lib/warning_log.h"

namespace edrive {

class Model;
class Workspace;

struct SolverStats {
  long steps = 0;
  long residual_evals = 0;
  long jacobian_evals = 0;
  long nonlinear_iters = 0;
  long error_test_fails = 0;
  int events = 0;
  int reinitialisations = 0;
  // Corrector failures recovered by a restart from the last accepted step (TransientOptions::max_corrector_restarts).
  int corrector_restarts = 0;
  // First steps after a (re)start taken with the algebraic unknowns out of IDAS's error test, because the test
  // failed there down to the minimum step (their start derivatives are unknown; TransientSolver::simulate).
  int algebraic_test_relaxations = 0;
};

// One mode switch at an event: "clutch1.mode" from -1 to 0.
struct ModeChange {
  std::string component;  // full name
  std::string mode;       // the mode's local name
  int from = 0, to = 0;
};

struct EventRecord {
  double time = 0.0;
  std::string root;                     // which zero crossing
  std::vector<std::string> components;  // components whose mode changed, once per switch
  std::vector<ModeChange> changes;      // every switch in order, including those of the event iteration
};

class Result {
 public:
  Result() = default;
  // A run's result: append() also counts each output time as an occasion of the run's warning log.
  explicit Result(const Model& model);
  // Room for `samples` rows (avoids regrowing the store during a run).
  void reserve(std::size_t samples);

  // Records the state y at output time t, with the variables the assembly eliminated (Model::eliminated(), computed
  // at (y, y') in the run's modes; y' may be nullptr: zeros), and counts the warnings that hold there in the run's
  // workspace (Model::count_warning_occasion): a transient run's warnings are counted per output time, at the
  // recorded state (not at the steps between).
  void append(Workspace& ws, double t, const double* y, const double* yp = nullptr);
  std::size_t num_samples() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<std::string>& units() const { return units_; }
  int column_index(const std::string& name) const;  // throws ModelError if unknown
  std::vector<double> column(const std::string& name) const;
  double value(std::size_t sample, int column) const { return data_[sample * names_.size() + static_cast<std::size_t>(column)]; }
  // All columns of one sample: the model's unknowns in order, then its eliminated variables.
  const double* row(std::size_t sample) const { return data_.data() + sample * names_.size(); }
  double final_value(const std::string& name) const;
  // Writes "time [s],name [unit],..." then one line per sample. Throws InputError naming the path.
  void write_csv(const std::string& path) const;

  SolverStats stats;
  std::vector<EventRecord> events;
  // What the components reported at the output times: the run's warning log, handed over by the solver at the end.
  WarningLog warnings;

 private:
  const Model* model_ = nullptr;
  std::vector<std::string> names_, units_;
  std::size_t num_unknowns_ = 0;  // the model's unknowns come first in every row
  std::vector<double> times_;
  std::vector<double> data_;  // row-major: sample x column
};

}  // namespace edrive
