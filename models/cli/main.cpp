// The `edrive` command-line tool. Every error ends with a message naming what failed and exit code 1.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/cli/bench_commands.h"
#include "models/cli/cycle_command.h"
#include "models/cli/diagnose_command.h"
#include "models/cli/example_command.h"
#include "models/cli/identify_command.h"
#include "models/cli/thermal_command.h"
#include "models/examples/torsional_chain.h"
#include "solver/transient_solver.h"

namespace {

struct ChainOptions {
  int n = 10;
  double stop_s = 1.0;
  double interval_s = 0.01;
  std::string out_csv;
  std::string json;
};

int run_chain(const ChainOptions& o, std::ostream& os) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  edrive::models::TorsionalChainSpec spec;
  spec.n = o.n;
  edrive::models::TorsionalChain chain(spec);
  const auto t1 = clock::now();
  edrive::TransientOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  edrive::TransientSolver solver(chain.model, opt);
  const edrive::Result r = solver.simulate(0.0, edrive::TransientSolver::grid(0.0, o.stop_s, o.interval_s));
  const auto t2 = clock::now();
  const double work = r.final_value(chain.work_name);
  const double heat = spec.C_housing_J_per_K * (r.final_value(chain.housing_T_name) - spec.T_start_K);
  const double stored = chain.stored_energy(r, r.num_samples() - 1);
  const double assemble_s = std::chrono::duration<double>(t1 - t0).count();
  const double solve_s = std::chrono::duration<double>(t2 - t1).count();

  os << fmt::format("Torsional chain: a {} N m torque step at t = {} s into {} inertias of {} kg m2 joined by\n"
                    "spring-dampers (c = {} N m/rad, d = {} N m s/rad), the last one tied to the housing.\n",
                    spec.torque_N_m, spec.t_step_s, spec.n, spec.J_kg_m2, spec.c_N_m_per_rad, spec.d_N_m_s_per_rad);
  os << fmt::format("  model: {} unknowns, {} Jacobian non-zeros; assembled in {:.3f} s\n", chain.model.size(),
                    chain.model.jacobian_pattern().nnz(), assemble_s);
  os << fmt::format("  IDA + KLU: {} steps, {} residual and {} Jacobian evaluations, {} event(s), {:.3f} s wall\n",
                    r.stats.steps, r.stats.residual_evals, r.stats.jacobian_evals, r.stats.events, solve_s);
  os << fmt::format("  at t = {} s: first inertia {:.4f} rad/s, last inertia {:.4f} rad/s, housing shaft twist {:.4e} rad\n",
                    o.stop_s, r.final_value(chain.speed_names.front()), r.final_value(chain.speed_names.back()),
                    r.final_value(chain.deflection_names.back()));
  os << fmt::format("  energy: input work {:.6f} J = stored {:.6f} J + heat {:.6f} J (balance error {:.2e} relative)\n",
                    work, stored, heat, std::abs(work - stored - heat) / std::max(std::abs(work), 1e-300));
  if (!o.out_csv.empty()) {
    r.write_csv(o.out_csv);
    os << "  trajectories: " << o.out_csv << "\n";
  }
  if (!o.json.empty()) {
    nlohmann::json j{{"n", spec.n},           {"unknowns", chain.model.size()}, {"steps", r.stats.steps},
                     {"events", r.stats.events}, {"wall_s", solve_s},            {"input_work_J", work},
                     {"stored_J", stored},     {"heat_J", heat}};
    std::ofstream f(o.json);
    if (!f) throw edrive::InputError(o.json + ": cannot open for writing");
    f << j.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"edrive: power losses of electric-vehicle transmissions (acausal DAE models, SUNDIALS IDA + KLU)"};
  app.require_subcommand(1);

  ChainOptions chain_opts;
  auto* chain = app.add_subcommand("chain", "simulate the torsional-chain demo model and check its energy balance");
  chain->add_option("--n", chain_opts.n, "number of inertias")->check(CLI::Range(1, 1000000));
  chain->add_option("--stop", chain_opts.stop_s, "stop time [s]")->check(CLI::PositiveNumber);
  chain->add_option("--interval", chain_opts.interval_s, "output interval [s]")->check(CLI::PositiveNumber);
  chain->add_option("--out", chain_opts.out_csv, "write the trajectories to this CSV file");
  chain->add_option("--json", chain_opts.json, "write a JSON summary");

  auto run_bench_command = edrive::cli::add_bench_commands(app);
  edrive::cli::add_example_command(app);
  auto run_diagnose_command = edrive::cli::add_diagnose_commands(app);
  auto run_thermal_command = edrive::cli::add_thermal_commands(app);
  auto run_cycle_command = edrive::cli::add_cycle_command(app);
  auto run_identify_command = edrive::cli::add_identify_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (chain->parsed()) return run_chain(chain_opts, std::cout);
    const int rc = run_bench_command();
    if (rc >= 0) return rc;
    const int rc2 = run_diagnose_command();
    if (rc2 >= 0) return rc2;
    const int rc3 = run_thermal_command();
    if (rc3 >= 0) return rc3;
    const int rc_cycle = run_cycle_command();
    if (rc_cycle >= 0) return rc_cycle;
    const int rc4 = run_identify_command();
    if (rc4 >= 0) return rc4;
  } catch (const edrive::Error& e) {
    std::cerr << "edrive: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "edrive: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
