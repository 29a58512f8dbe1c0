// Benchmarks of the core (Google Benchmark).
//
//   BM_ChainAssemble/N  construction + assembly of models::TorsionalChain (meter_energy = false) with N inertias
//   BM_ChainSolve/N     one transient run of that model over 1 s, output every 0.01 s, TransientOptions defaults
//                       (rtol 1e-6, atol 1e-8 per unit of nominal); the model is built once, outside the timing
//   BM_HandCoded/N      the same system as a hand-written IDAS + KLU program (hand_coded_chain.h, a baseline,
//                       not library code), same tolerances, event and output grid; before its first timed run per N
//                       it checks (untimed) that its layout and final state match the framework's, else it aborts
//   BM_ResidualCall/N, BM_JacobianCall/N, BM_ZeroCrossingsCall/N   one call of Model::residual / jacobian /
//                       zero_crossings, and BM_HandResidualCall/N, BM_HandJacobianCall/N the baseline's -- what a
//                       solve step is made of, to locate the framework's overhead
//
// A custom main runs them with a capturing ConsoleReporter and prints, from the same run, the
// framework / hand-coded wall-time ratio at N = 100 (target <= 1.15) and N = 10000 (<= 1.3), and the scaling exponent (<= 1.05)
// log(t_10000 / t_100) / log(100) of the framework's solve. Run with `make bench` (or ./edrive_bench; the usual
// --benchmark_filter etc. flags work, the summary lists what was run).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/examples/torsional_chain.h"
#include "solver/transient_solver.h"
#include "tests/bench/hand_coded_chain.h"

namespace {

constexpr double kStop = 1.0;
constexpr double kInterval = 0.01;
constexpr int kBaselineN = 100;  // the ratio is taken here
// Issue 15's figures: ratio at N = 100 and at N = 10000, and the exponent of the framework's solve time.
constexpr double kRatioTarget = 1.15;
constexpr double kLargeRatioTarget = 1.3;
constexpr double kExponentTarget = 1.05;
// "About 1e-5": at rtol 1e-6 / atol 1e-8 either solution is ~1.3e-5 (N = 10: up to 2.5e-5) away from an
// rtol 1e-10 reference at t = 1 s, and round-off differences between the two residuals/Jacobians (the
// framework's pattern also holds explicit zeros) let the step sequences drift apart, so they differ by about that.
constexpr double kVerifyRelTol = 5e-5;

edrive::models::TorsionalChainSpec chain_spec(int n) {
  edrive::models::TorsionalChainSpec s;
  s.n = n;
  s.meter_energy = false;
  return s;
}

edrive::bench::HandCodedChainSpec hand_spec(int n) {
  const auto s = chain_spec(n);
  const edrive::TransientOptions o;
  edrive::bench::HandCodedChainSpec h;
  h.n = n;
  h.J = s.J_kg_m2;
  h.c = s.c_N_m_per_rad;
  h.d = s.d_N_m_s_per_rad;
  h.torque = s.torque_N_m;
  h.t_step = s.t_step_s;
  h.rtol = o.rtol;
  h.atol = o.atol;
  h.max_steps = o.max_steps;
  return h;
}

const std::vector<double>& output_grid() {
  static const std::vector<double> g = edrive::TransientSolver::grid(0.0, kStop, kInterval);
  return g;
}

// Models built once per N and reused by every iteration (assembly is benchmarked separately).
edrive::models::TorsionalChain& cached_chain(int n) {
  static std::map<int, std::unique_ptr<edrive::models::TorsionalChain>> cache;
  auto& p = cache[n];
  if (!p) p = std::make_unique<edrive::models::TorsionalChain>(chain_spec(n));
  return *p;
}

// Final state and step count of the last framework run per N (BM_ChainSolve records it after its timed loop, so
// the baseline's verification need not solve the framework model again).
struct FrameworkFinal {
  std::vector<double> y;
  long steps = 0;
};
std::map<int, FrameworkFinal>& framework_finals() {
  static std::map<int, FrameworkFinal> m;
  return m;
}

edrive::Result solve_framework(edrive::models::TorsionalChain& chain) {
  // Every simulate() runs in a fresh workspace: a second run starts with the step off again.
  edrive::TransientSolver solver(chain.model, edrive::TransientOptions{});
  return solver.simulate(0.0, output_grid());
}

void set_run_counters(benchmark::State& state, long steps, long res_evals, long jac_evals, int unknowns) {
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["res_evals"] = static_cast<double>(res_evals);
  state.counters["jac_evals"] = static_cast<double>(jac_evals);
  state.counters["unknowns"] = unknowns;
}

void BM_ChainAssemble(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  int size = 0;
  long nnz = 0;
  for (auto _ : state) {
    edrive::models::TorsionalChain chain(chain_spec(n));
    size = chain.model.size();
    nnz = static_cast<long>(chain.model.jacobian_pattern().nnz());
    benchmark::DoNotOptimize(size);
  }
  state.counters["unknowns"] = size;
  state.counters["jac_nnz"] = static_cast<double>(nnz);
}

void BM_ChainSolve(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto& chain = cached_chain(n);  // built outside the timed loop
  edrive::SolverStats stats;
  edrive::Result last;
  for (auto _ : state) {
    edrive::Result r = solve_framework(chain);
    stats = r.stats;
    benchmark::DoNotOptimize(r);
    last = std::move(r);
  }
  set_run_counters(state, stats.steps, stats.residual_evals, stats.jacobian_evals, chain.model.size());
  if (last.num_samples() > 0) {
    const std::size_t k = last.num_samples() - 1;
    FrameworkFinal f;
    for (int i = 0; i < chain.model.size(); ++i) f.y.push_back(last.value(k, i));
    f.steps = stats.steps;
    framework_finals()[n] = std::move(f);
  }
}

// Once per N, untimed: the baseline must have the framework's layout and reach the framework's final state.
// Returns an empty string if equivalent, else the reason.
std::string verify_hand_coded(int n) {
  auto& chain = cached_chain(n);
  const auto& unknowns = chain.model.unknowns();
  const auto layout = edrive::bench::hand_coded_chain_layout(n);
  char buf[512];
  if (static_cast<int>(unknowns.size()) != edrive::bench::hand_coded_chain_size(n)) {
    std::snprintf(buf, sizeof buf, "framework assembles %zu unknowns, the hand-coded chain has %d", unknowns.size(),
                  edrive::bench::hand_coded_chain_size(n));
    return buf;
  }
  for (std::size_t i = 0; i < unknowns.size(); ++i) {
    const auto& u = unknowns[i];
    const auto& h = layout[i];
    if (u.name != h.name || u.nominal != h.nominal || u.differential != h.differential) {
      std::snprintf(buf, sizeof buf, "unknown %zu: framework '%s' (nominal %g, differential %d), hand-coded '%s' (%g, %d)",
                    i, u.name.c_str(), u.nominal, int(u.differential), h.name.c_str(), h.nominal, int(h.differential));
      return buf;
    }
  }
  if (framework_finals().count(n) == 0) {  // BM_ChainSolve/N was not run (filtered out): solve here
    const edrive::Result r = solve_framework(chain);
    FrameworkFinal f;
    for (int i = 0; i < chain.model.size(); ++i) f.y.push_back(r.value(r.num_samples() - 1, i));
    f.steps = r.stats.steps;
    framework_finals()[n] = std::move(f);
  }
  const FrameworkFinal& fw = framework_finals().at(n);
  const auto hc = edrive::bench::run_hand_coded_chain(hand_spec(n), output_grid());
  double worst = 0.0;
  std::size_t worst_i = 0;
  for (std::size_t i = 0; i < unknowns.size(); ++i) {
    const double a = fw.y[i];
    const double b = hc.y_final[i];
    // Relative to the value, floored at the unknown's nominal scale (an unknown that ends near 0).
    const double rel = std::abs(a - b) / std::max(std::abs(a), unknowns[i].nominal);
    if (rel > worst) {
      worst = rel;
      worst_i = i;
    }
  }
  std::printf("verify N=%d: framework vs hand-coded final state at t = %g s: max relative difference %.3g (%s); "
              "steps %ld vs %ld\n",
              n, kStop, worst, unknowns[worst_i].name.c_str(), fw.steps, hc.steps);
  if (!(worst <= kVerifyRelTol)) {
    std::snprintf(buf, sizeof buf, "hand-coded final state differs from the framework's: %.3g relative at '%s' (limit %g)",
                  worst, unknowns[worst_i].name.c_str(), kVerifyRelTol);
    return buf;
  }
  return {};
}

void BM_HandCoded(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  static std::map<int, std::string> verified;  // N -> "" (ok) or the failure
  if (verified.count(n) == 0) verified[n] = verify_hand_coded(n);
  if (!verified[n].empty()) {
    state.SkipWithError(verified[n].c_str());
    return;
  }
  const auto spec = hand_spec(n);
  edrive::bench::HandCodedChainResult r;
  for (auto _ : state) {
    r = edrive::bench::run_hand_coded_chain(spec, output_grid());
    benchmark::DoNotOptimize(r);
  }
  set_run_counters(state, r.steps, r.residual_evals, r.jacobian_evals, edrive::bench::hand_coded_chain_size(n));
}

// --- Per-call costs of the callbacks IDAS drives (what the solve time is made of), framework vs hand-coded. ---

// A state away from the start values (values do not change the cost; it avoids all-zero shortcuts).
void probe_state(int size, std::vector<double>& y, std::vector<double>& yp) {
  y.resize(static_cast<std::size_t>(size));
  yp.resize(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) {
    y[static_cast<std::size_t>(i)] = 0.1 * std::sin(0.37 * i + 0.1);
    yp[static_cast<std::size_t>(i)] = 0.2 * std::cos(0.53 * i + 0.2);
  }
}

void BM_ResidualCall(benchmark::State& state) {  // edrive::Model::residual
  auto& chain = cached_chain(static_cast<int>(state.range(0)));
  std::vector<double> y, yp, F(static_cast<std::size_t>(chain.model.size()));
  probe_state(chain.model.size(), y, yp);
  edrive::Workspace ws = chain.model.make_workspace();
  for (auto _ : state) {
    chain.model.residual(ws, 0.5, y.data(), yp.data(), F.data());
    benchmark::DoNotOptimize(F.data());
    benchmark::ClobberMemory();
  }
}

void BM_HandResidualCall(benchmark::State& state) {
  const auto spec = hand_spec(static_cast<int>(state.range(0)));
  const int size = edrive::bench::hand_coded_chain_size(spec.n);
  std::vector<double> y, yp, F(static_cast<std::size_t>(size));
  probe_state(size, y, yp);
  for (auto _ : state) {
    edrive::bench::hand_coded_chain_residual(spec, 1, y.data(), yp.data(), F.data());
    benchmark::DoNotOptimize(F.data());
    benchmark::ClobberMemory();
  }
}

void BM_JacobianCall(benchmark::State& state) {  // edrive::Model::jacobian (the solver also copies the pattern)
  auto& chain = cached_chain(static_cast<int>(state.range(0)));
  std::vector<double> y, yp, data(static_cast<std::size_t>(chain.model.jacobian_pattern().nnz()));
  probe_state(chain.model.size(), y, yp);
  edrive::Workspace ws = chain.model.make_workspace();
  for (auto _ : state) {
    chain.model.jacobian(ws, 0.5, y.data(), yp.data(), 1e4, data.data());
    benchmark::DoNotOptimize(data.data());
    benchmark::ClobberMemory();
  }
  state.counters["nnz"] = static_cast<double>(data.size());
}

void BM_HandJacobianCall(benchmark::State& state) {
  const auto spec = hand_spec(static_cast<int>(state.range(0)));
  const int size = edrive::bench::hand_coded_chain_size(spec.n);
  const auto nnz = static_cast<std::size_t>(edrive::bench::hand_coded_chain_nnz(spec.n));
  std::vector<double> y, yp, data(nnz);
  std::vector<long long> col_ptr(static_cast<std::size_t>(size) + 1), row_ind(nnz);
  probe_state(size, y, yp);
  for (auto _ : state) {
    edrive::bench::hand_coded_chain_jacobian(spec, 1e4, y.data(), col_ptr.data(), row_ind.data(), data.data());
    benchmark::DoNotOptimize(data.data());
    benchmark::ClobberMemory();
  }
  state.counters["nnz"] = static_cast<double>(nnz);
}

void BM_ZeroCrossingsCall(benchmark::State& state) {  // edrive::Model::zero_crossings (the chain has one root)
  auto& chain = cached_chain(static_cast<int>(state.range(0)));
  std::vector<double> y, yp, g(static_cast<std::size_t>(std::max(1, chain.model.num_zero_crossings())));
  probe_state(chain.model.size(), y, yp);
  edrive::Workspace ws = chain.model.make_workspace();
  for (auto _ : state) {
    chain.model.zero_crossings(ws, 0.5, y.data(), yp.data(), g.data());
    benchmark::DoNotOptimize(g.data());
    benchmark::ClobberMemory();
  }
}

// Registration (run order). Iteration budgets keep the whole run near a minute and a half on a 2-core machine.
// At N = 100 the framework and the baseline alternate, one repetition each, so a change in machine load
// during the run hits both sides of the ratio alike.
void register_benchmarks() {
  using benchmark::kMillisecond;
  benchmark::RegisterBenchmark("BM_ChainAssemble", BM_ChainAssemble)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)
      ->Unit(kMillisecond)->UseRealTime()->MinTime(0.2);
  for (auto* fn : {BM_ResidualCall, BM_HandResidualCall, BM_JacobianCall, BM_HandJacobianCall, BM_ZeroCrossingsCall}) {
    const char* name = fn == BM_ResidualCall       ? "BM_ResidualCall"
                       : fn == BM_HandResidualCall ? "BM_HandResidualCall"
                       : fn == BM_JacobianCall     ? "BM_JacobianCall"
                       : fn == BM_HandJacobianCall ? "BM_HandJacobianCall"
                                                   : "BM_ZeroCrossingsCall";
    benchmark::RegisterBenchmark(name, fn)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond)
        ->MinTime(0.1);
  }
  benchmark::RegisterBenchmark("BM_ChainSolve", BM_ChainSolve)->Arg(10)->Unit(kMillisecond)->UseRealTime()
      ->MinTime(0.3)->Repetitions(3);
  benchmark::RegisterBenchmark("BM_HandCoded", BM_HandCoded)->Arg(10)->Unit(kMillisecond)->UseRealTime()
      ->MinTime(0.3)->Repetitions(3);
  for (int rep = 0; rep < 5; ++rep) {
    benchmark::RegisterBenchmark("BM_ChainSolve", BM_ChainSolve)->Arg(kBaselineN)->Unit(kMillisecond)->UseRealTime()
        ->MinTime(0.5);
    benchmark::RegisterBenchmark("BM_HandCoded", BM_HandCoded)->Arg(kBaselineN)->Unit(kMillisecond)->UseRealTime()
        ->MinTime(0.5);
  }
  benchmark::RegisterBenchmark("BM_ChainSolve", BM_ChainSolve)->Arg(1000)->Unit(kMillisecond)->UseRealTime()
      ->Iterations(1)->Repetitions(2);
  benchmark::RegisterBenchmark("BM_HandCoded", BM_HandCoded)->Arg(1000)->Unit(kMillisecond)->UseRealTime()
      ->Iterations(1)->Repetitions(2);
  benchmark::RegisterBenchmark("BM_ChainSolve", BM_ChainSolve)->Arg(10000)->Unit(kMillisecond)->UseRealTime()
      ->Iterations(1);
  benchmark::RegisterBenchmark("BM_HandCoded", BM_HandCoded)->Arg(10000)->Unit(kMillisecond)->UseRealTime()
      ->Iterations(1);
}

// Console output as usual, plus the per-run real and CPU time [s] and the counters of every repetition.
class CapturingReporter : public benchmark::ConsoleReporter {
 public:
  struct Sample {
    double seconds = NAN;  // real (wall) time per run
    double cpu_seconds = NAN;
    double steps = NAN;
    double unknowns = NAN;
  };
  std::map<std::string, std::map<int, std::vector<Sample>>> samples;  // function -> N -> repetitions
  std::vector<std::string> errors;

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) {
        errors.push_back(r.benchmark_name() + ": " + r.error_message);
        continue;
      }
      if (r.run_type != Run::RT_Iteration || r.iterations <= 0) continue;
      const int n = std::atoi(r.run_name.args.c_str());
      auto counter = [&](const char* k) {
        auto it = r.counters.find(k);
        return it == r.counters.end() ? NAN : it->second.value;
      };
      const auto iters = static_cast<double>(r.iterations);
      samples[r.run_name.function_name][n].push_back(
          {r.real_accumulated_time / iters, r.cpu_accumulated_time / iters, counter("steps"), counter("unknowns")});
    }
  }

  // The repetition with the median real time (lower median); nullopt if not run.
  std::optional<Sample> median(const std::string& fn, int n) const {
    const auto* v = find(fn, n);
    if (v == nullptr) return std::nullopt;
    std::vector<Sample> sorted = *v;
    std::sort(sorted.begin(), sorted.end(), [](const Sample& a, const Sample& b) { return a.seconds < b.seconds; });
    return sorted[(sorted.size() - 1) / 2];
  }
  // The fastest repetition.
  std::optional<Sample> fastest(const std::string& fn, int n) const {
    const auto* v = find(fn, n);
    if (v == nullptr) return std::nullopt;
    return *std::min_element(v->begin(), v->end(), [](const Sample& a, const Sample& b) { return a.seconds < b.seconds; });
  }

 private:
  const std::vector<Sample>* find(const std::string& fn, int n) const {
    auto f = samples.find(fn);
    if (f == samples.end()) return nullptr;
    auto it = f->second.find(n);
    return it == f->second.end() || it->second.empty() ? nullptr : &it->second;
  }
};

void print_summary(const CapturingReporter& rep) {
  using S = CapturingReporter::Sample;
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M %Z", std::localtime(&now));
  std::printf("\n=== edrive benchmark summary (%s; per run, median of the repetitions) ===\n", date);
  std::printf("| N | unknowns | assembly [ms] | framework solve [ms] | steps | per step [us] | hand-coded solve [ms] | "
              "hand-coded steps | hand-coded per step [us] | ratio (wall) | ratio (CPU) |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {10, 100, 1000, 10000}) {
    const auto fw = rep.median("BM_ChainSolve", n);
    const auto hc = rep.median("BM_HandCoded", n);
    const auto as = rep.median("BM_ChainAssemble", n);
    if (!fw && !hc && !as) continue;
    const S f = fw.value_or(S{}), h = hc.value_or(S{}), a = as.value_or(S{});
    std::printf("| %d | %.0f | %.3g | %.4g | %.0f | %.3g | %.4g | %.0f | %.3g | %.2f | %.2f |\n", n,
                fw ? f.unknowns : a.unknowns, a.seconds * 1e3, f.seconds * 1e3, f.steps, f.seconds / f.steps * 1e6,
                h.seconds * 1e3, h.steps, h.seconds / h.steps * 1e6, f.seconds / h.seconds, f.cpu_seconds / h.cpu_seconds);
  }

  std::printf("\nPer call (CPU time) [us]:\n| N | Model::residual | hand-coded residual | ratio | Model::jacobian | "
              "hand-coded Jacobian | ratio | Model::zero_crossings |\n|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : {10, 100, 1000, 10000}) {
    auto cpu_us = [&](const char* fn) {
      const auto v = rep.median(fn, n);
      return v ? v->cpu_seconds * 1e6 : NAN;
    };
    const double r = cpu_us("BM_ResidualCall"), hr = cpu_us("BM_HandResidualCall");
    const double j = cpu_us("BM_JacobianCall"), hj = cpu_us("BM_HandJacobianCall");
    const double z = cpu_us("BM_ZeroCrossingsCall");
    if (std::isnan(r) && std::isnan(hr) && std::isnan(j) && std::isnan(hj) && std::isnan(z)) continue;
    std::printf("| %d | %.3g | %.3g | %.1f | %.3g | %.3g | %.1f | %.3g |\n", n, r, hr, r / hr, j, hj, j / hj, z);
  }

  const auto fw = rep.median("BM_ChainSolve", kBaselineN), hc = rep.median("BM_HandCoded", kBaselineN);
  const auto fw_min = rep.fastest("BM_ChainSolve", kBaselineN), hc_min = rep.fastest("BM_HandCoded", kBaselineN);
  if (fw && hc) {
    const double ratio = fw->seconds / hc->seconds;
    std::printf("\nframework / hand-coded wall-time ratio at N = %d: %.3f (median repetitions; fastest repetitions "
                "%.3f; CPU time %.3f) -- target <= %.2f: %s\n",
                kBaselineN, ratio, fw_min->seconds / hc_min->seconds, fw->cpu_seconds / hc->cpu_seconds, kRatioTarget,
                ratio <= kRatioTarget ? "met" : "NOT met");
  } else {
    std::printf("\nframework / hand-coded ratio at N = %d: not measured (needs BM_ChainSolve/%d and BM_HandCoded/%d)\n",
                kBaselineN, kBaselineN, kBaselineN);
  }
  const auto fw_large = rep.median("BM_ChainSolve", 10000), hc_large = rep.median("BM_HandCoded", 10000);
  if (fw_large && hc_large) {
    const double ratio = fw_large->seconds / hc_large->seconds;
    std::printf("framework / hand-coded wall-time ratio at N = 10000: %.3f (CPU time %.3f) -- target <= %.2f: %s\n", ratio,
                fw_large->cpu_seconds / hc_large->cpu_seconds, kLargeRatioTarget, ratio <= kLargeRatioTarget ? "met" : "NOT met");
  }
  auto exponent = [](const std::optional<S>& a, const std::optional<S>& b, auto time) {
    return std::log(time(*b) / time(*a)) / std::log(100.0);
  };
  const auto a = rep.median("BM_ChainSolve", 100), b = rep.median("BM_ChainSolve", 10000);
  if (a && b) {
    std::printf("scaling exponent of the framework solve, log(t_10000 / t_100) / log(100): %.3f (CPU time %.3f; per "
                "step %.3f, steps %.0f -> %.0f)\n",
                exponent(a, b, [](const S& s) { return s.seconds; }), exponent(a, b, [](const S& s) { return s.cpu_seconds; }),
                exponent(a, b, [](const S& s) { return s.seconds / s.steps; }), a->steps, b->steps);
    std::printf("  -- target <= %.2f: %s\n", kExponentTarget,
                exponent(a, b, [](const S& s) { return s.seconds; }) <= kExponentTarget ? "met" : "NOT met");
  } else {
    std::printf("scaling exponent: not measured (needs BM_ChainSolve/100 and /10000 in the same run)\n");
  }
  const auto ha = rep.median("BM_HandCoded", 100), hb = rep.median("BM_HandCoded", 10000);
  if (ha && hb)
    std::printf("scaling exponent of the hand-coded baseline, same definition: %.3f (CPU time %.3f)\n",
                exponent(ha, hb, [](const S& s) { return s.seconds; }), exponent(ha, hb, [](const S& s) { return s.cpu_seconds; }));
}

}  // namespace

int main(int argc, char** argv) {
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  CapturingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  print_summary(reporter);
  if (!reporter.errors.empty()) {
    std::fprintf(stderr, "\nbenchmark aborted:\n");
    for (const auto& e : reporter.errors) std::fprintf(stderr, "  %s\n", e.c_str());
    return 1;
  }
  return 0;
}
