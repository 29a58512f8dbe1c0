#include "models/cli/chain_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "models/examples/torsional_chain.h"
#include "solver/transient_solver.h"

namespace edrive::cli {

int run_chain(const ChainOptions& o, std::ostream& os) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  models::TorsionalChainSpec spec;
  spec.n = o.n;
  models::TorsionalChain chain(spec);
  const auto t1 = clock::now();
  TransientOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  TransientSolver solver(chain.model, opt);
  const Result r = solver.simulate(0.0, TransientSolver::grid(0.0, o.stop_s, o.interval_s));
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
    if (!f) throw InputError(o.json + ": cannot open for writing");
    f << j.dump(2) << "\n";
  }
  return 0;
}

void add_chain_command(CLI::App& app, CommandTable& table) {
  auto o = std::make_shared<ChainOptions>();
  auto* chain = app.add_subcommand("chain", "simulate the torsional-chain demo model and check its energy balance");
  chain->add_option("--n", o->n, "number of inertias")->check(CLI::Range(1, 1000000));
  chain->add_option("--stop", o->stop_s, "stop time [s]")->check(CLI::PositiveNumber);
  chain->add_option("--interval", o->interval_s, "output interval [s]")->check(CLI::PositiveNumber);
  chain->add_option("--out", o->out_csv, "write the trajectories to this CSV file");
  chain->add_option("--json", o->json, "write a JSON summary");
  table.add(chain, [o](std::ostream& os) { return run_chain(*o, os); });
}

}  // namespace edrive::cli
