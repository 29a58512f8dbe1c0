// Property test of the event handling (issue 14): every bundled example and every friction element (clutch,
// brake, bearing friction), run at randomly drawn output intervals (1e-4 .. 0.05 s, a third of them putting
// output times on a reference event time), stop times (some on an event time) and rtol (1e-4 .. 1e-8), seeded.
// Every run must finish; its mode switches must be the reference sequence (component, from, to) at the
// reference times; and every unknown must stay within its tolerance band around a tight run (rtol 1e-10) on
// the same output grid.
//
// References: the MSL friction examples' event rows (tests/models/msl_reference_events.h); for the friction
// elements, hand calculations (below), against which the tight runs are checked first.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "components/rotary/bearing_friction.h"
#include "components/rotary/brake.h"
#include "components/rotary/clutch.h"
#include "components/rotary/inertia.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "components/signal/step.h"
#include "lib/model.h"
#include "models/examples/example_catalog.h"
#include "solver/transient_solver.h"
#include "tests/models/msl_reference_events.h"

namespace edrive::models {
namespace {

// A run's trajectories: time first, then one column per unknown (or per example column), and its events.
struct Trajectories {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::vector<EventRecord> events;
};

struct Case {
  std::string name;
  double stop_s;
  std::vector<RefEvent> events;  // the reference mode sequence; components by full name
  std::vector<std::string> friction_elements;  // the components whose switches the sequence lists
  double reference_time_accuracy_s;  // of the reference event times: hand values exact, Dymola's 1e-4 s
  std::function<Trajectories(const std::vector<double>& times, double rtol, double atol)> run;
  // Hand solution of some columns at time t (friction elements only): (column, value).
  std::function<std::vector<std::pair<std::string, double>>(double t)> exact;
};

Trajectories from_example(const std::string& name, const std::vector<double>& times, double rtol, double atol) {
  ExampleTable t = run_example_at(name, times, rtol, atol);
  return {std::move(t.names), std::move(t.rows), std::move(t.events)};
}

Trajectories from_model(Model& m, const std::vector<double>& times, double rtol, double atol) {
  TransientOptions o;
  o.rtol = rtol;
  o.atol = atol;
  TransientSolver solver(m, o);
  const Result r = solver.simulate(0.0, times);
  Trajectories run;
  run.names.push_back("time");
  for (const auto& n : r.names()) run.names.push_back(n);
  for (std::size_t k = 0; k < r.num_samples(); ++k) {
    std::vector<double> row{r.times()[k]};
    row.insert(row.end(), r.row(k), r.row(k) + r.names().size());
    run.rows.push_back(std::move(row));
  }
  run.events = r.events;
  return run;
}

// J1 = 1 kg m2 at 10 rad/s drives J2 = 1 kg m2 at rest through a clutch (fn 10 N, mu 0.5, cgeo 1 m: 5 N m),
// w_rel = w2 - w1 < 0: backward sliding, w1 = 10 - 5 t, w2 = 5 t, lock at t = 1 s (both 5 rad/s). At 2 s a
// 12 N m step on J1 needs 6 N m through the clutch to keep J2 with it, above tau0_max = 5 N m: break-away at
// the step's instant (a switch no root of the clutch sees: event iteration), then w1' = 12 - 5 = 7,
// w2' = 5 rad/s2.
Case clutch_case() {
  Case c{"ClutchLockAndBreakAway", 3.0, {{1.0, "cl.clutch", -1, 0}, {2.0, "cl.clutch", 0, -1}}, {"cl.clutch"}, 1e-9, nullptr, nullptr};
  c.run = [](const std::vector<double>& times, double rtol, double atol) {
    Model m("cl");
    auto& J1 = m.add<Inertia>("J1", 1.0, 10.0);
    ClutchSpec spec;
    spec.fn_max_N = 10.0;
    spec.initial_mode = FrictionMode::Backward;
    auto& clutch = m.add<Clutch>("clutch", spec);
    auto& J2 = m.add<Inertia>("J2", 1.0, 0.0);
    auto& press = m.add<Constant>("press", 1.0);
    auto& drive = m.add<TorqueSource>("drive");
    auto& step = m.add<Step>("step", 12.0, 0.0, 2.0, "N.m");
    m.connect(J1.flange_b, clutch.flange_a);
    m.connect(clutch.flange_b, J2.flange_a);
    m.connect(press.y, clutch.f_normalized);
    m.connect(drive.flange, J1.flange_a);
    m.connect(step.y, drive.tau);
    m.assemble();
    return from_model(m, times, rtol, atol);
  };
  c.exact = [](double t) -> std::vector<std::pair<std::string, double>> {
    if (t <= 1.0) return {{"cl.J1.flange_a.w", 10.0 - 5.0 * t}, {"cl.J2.flange_a.w", 5.0 * t}};
    if (t <= 2.0) return {{"cl.J1.flange_a.w", 5.0}, {"cl.J2.flange_a.w", 5.0}};
    return {{"cl.J1.flange_a.w", 5.0 + 7.0 * (t - 2.0)}, {"cl.J2.flange_a.w", 5.0 + 5.0 * (t - 2.0)}};
  };
  return c;
}

// A flywheel J = 2 kg m2 at 20 rad/s braked against the housing (fn 100 N, mu 0.5, cgeo 0.1 m: 5 N m):
// w = 20 - 2.5 t, stuck at t = 8 s. A 7 N m step at 10 s exceeds tau0_max = 5 N m: break-away at once, then
// w' = (7 - 5) / 2 = 1 rad/s2.
Case brake_case() {
  Case c{"BrakeStopAndBreakAway", 12.0, {{8.0, "br.brake", 1, 0}, {10.0, "br.brake", 0, 1}}, {"br.brake"}, 1e-9, nullptr, nullptr};
  c.run = [](const std::vector<double>& times, double rtol, double atol) {
    Model m("br");
    auto& J = m.add<Inertia>("J", 2.0, 20.0);
    BrakeSpec spec;
    spec.fn_max_N = 100.0;
    spec.cgeo_m = 0.1;
    spec.initial_mode = FrictionMode::Forward;
    auto& brake = m.add<Brake>("brake", spec);
    auto& press = m.add<Constant>("press", 1.0);
    auto& drive = m.add<TorqueSource>("drive");
    auto& step = m.add<Step>("step", 7.0, 0.0, 10.0, "N.m");
    m.connect(J.flange_b, brake.flange_a);
    m.connect(press.y, brake.f_normalized);
    m.connect(drive.flange, J.flange_a);
    m.connect(step.y, drive.tau);
    m.assemble();
    return from_model(m, times, rtol, atol);
  };
  c.exact = [](double t) -> std::vector<std::pair<std::string, double>> {
    if (t <= 8.0) return {{"br.J.flange_a.w", 20.0 - 2.5 * t}};
    if (t <= 10.0) return {{"br.J.flange_a.w", 0.0}};
    return {{"br.J.flange_a.w", t - 10.0}};
  };
  return c;
}

// J = 1 kg m2 at 5 rad/s on a bearing with 2 N m sliding friction (peak 1.2: tau0_max = 2.4 N m):
// w = 5 - 2 t, stuck at 2.5 s; a 3 N m step at 4 s breaks it away at once, then w' = 3 - 2 = 1 rad/s2.
Case bearing_case() {
  Case c{"BearingFrictionStopAndBreakAway", 5.0, {{2.5, "bf.bearing", 1, 0}, {4.0, "bf.bearing", 0, 1}}, {"bf.bearing"}, 1e-9, nullptr, nullptr};
  c.run = [](const std::vector<double>& times, double rtol, double atol) {
    Model m("bf");
    auto& J = m.add<Inertia>("J", 1.0, 5.0);
    BearingFrictionSpec spec;
    spec.tau_pos = {{0.0, 2.0}};
    spec.peak = 1.2;
    spec.initial_mode = FrictionMode::Forward;
    auto& bearing = m.add<BearingFriction>("bearing", spec);
    auto& drive = m.add<TorqueSource>("drive");
    auto& step = m.add<Step>("step", 3.0, 0.0, 4.0, "N.m");
    m.connect(J.flange_b, bearing.flange_a);
    m.connect(drive.flange, J.flange_a);
    m.connect(step.y, drive.tau);
    m.assemble();
    return from_model(m, times, rtol, atol);
  };
  c.exact = [](double t) -> std::vector<std::pair<std::string, double>> {
    if (t <= 2.5) return {{"bf.J.flange_a.w", 5.0 - 2.0 * t}};
    if (t <= 4.0) return {{"bf.J.flange_a.w", 0.0}};
    return {{"bf.J.flange_a.w", t - 4.0}};
  };
  return c;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const ExampleInfo& info : example_catalog()) {
    // docs/validation.md: the MSL reference event times (Dymola, tolerance 1e-6) are matched within 1e-4 s.
    Case c{info.name, info.stop_time_s, {}, {}, 1e-4, nullptr, nullptr};
    if (info.name == "CoupledClutches") c.events = coupled_clutches_events();
    if (info.name == "Friction") c.events = friction_events();
    for (const auto& e : c.events)
      if (std::find(c.friction_elements.begin(), c.friction_elements.end(), e.component) == c.friction_elements.end())
        c.friction_elements.push_back(e.component);
    const std::string name = info.name;
    c.run = [name](const std::vector<double>& times, double rtol, double atol) { return from_example(name, times, rtol, atol); };
    cases.push_back(std::move(c));
  }
  cases.push_back(clutch_case());
  cases.push_back(brake_case());
  cases.push_back(bearing_case());
  return cases;
}

struct Draw {
  std::size_t case_index;
  double interval, stop, rtol;
  bool on_event;
};

// Output interval, stop time and rtol of draw k. A third of the draws put output times on a reference event
// time (interval = t_event / j), some stop exactly at one.
Draw draw(std::mt19937_64& rng, const std::vector<Case>& cases, std::size_t k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Draw d{k % cases.size(), 0.0, 0.0, std::pow(10.0, -8.0 + 4.0 * u(rng)), false};
  const Case& c = cases[d.case_index];
  d.interval = std::pow(10.0, -4.0 + (std::log10(0.05) + 4.0) * u(rng));
  d.stop = c.stop_s * (0.3 + 0.7 * u(rng));
  if (!c.events.empty() && u(rng) < 1.0 / 3.0) {
    const RefEvent& e = c.events[static_cast<std::size_t>(u(rng) * static_cast<double>(c.events.size())) % c.events.size()];
    const double j_min = std::ceil(e.t / 0.05), j_max = std::floor(e.t / 1e-4);
    const double j = std::round(j_min + (j_max - j_min) * u(rng));
    d.interval = e.t / j;
    d.on_event = true;
    if (u(rng) < 0.3) d.stop = e.t;
  }
  d.stop = std::max(d.stop, 2.0 * d.interval);
  return d;
}

// Every mode switch of a run's friction elements in order: (time, component, from, to). The other switches
// (the steps' and sines' own modes) have no reference.
std::vector<RefEvent> switches(const Trajectories& run, const std::vector<std::string>& friction_elements) {
  std::vector<RefEvent> out;
  for (const auto& ev : run.events)
    for (const auto& mc : ev.changes)
      if (std::find(friction_elements.begin(), friction_elements.end(), mc.component) != friction_elements.end())
        out.push_back({ev.time, mc.component, mc.from, mc.to});
  return out;
}

// Event time band: the reference's own accuracy, plus the shift of a located event by the integration error
// of the states that cross (grows with rtol and with the time they have been integrated over).
double event_band(const Case& c, double rtol) { return c.reference_time_accuracy_s + 50.0 * rtol * std::max(1.0, c.stop_s); }

void expect_reference_sequence(const Trajectories& run, const Case& c, const Draw& d) {
  const double band = event_band(c, d.rtol);
  std::vector<RefEvent> expected;
  for (const auto& e : c.events)
    if (e.t < d.stop - band) expected.push_back(e);
  std::vector<RefEvent> got = switches(run, c.friction_elements);
  // A reference event within the band of the stop time may or may not have happened.
  if (got.size() == expected.size() + 1 && got.back().t >= d.stop - band) got.pop_back();
  std::string listed;
  for (const auto& e : got) listed += fmt::format(" {} {}->{} at {:.9g};", e.component, e.from, e.to, e.t);
  ASSERT_EQ(got.size(), expected.size()) << "number of mode switches:" << listed;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].component, expected[i].component) << "switch " << i;
    EXPECT_EQ(got[i].from, expected[i].from) << "switch " << i << " of " << got[i].component;
    EXPECT_EQ(got[i].to, expected[i].to) << "switch " << i << " of " << got[i].component;
    EXPECT_NEAR(got[i].t, expected[i].t, band) << "switch " << i << " of " << got[i].component;
  }
}

bool is_mode_column(const std::string& name) { return name.size() >= 4 && name.compare(name.size() - 4, 4, "mode") == 0; }

// Largest |x| of each column over the tight run: the scale of its absolute band.
std::vector<double> column_scales(const Trajectories& tight) {
  std::vector<double> scale(tight.names.size(), 0.0);
  for (const auto& row : tight.rows)
    for (std::size_t i = 0; i < row.size(); ++i) scale[i] = std::max(scale[i], std::abs(row[i]));
  return scale;
}

// Within kBand * (rtol * (|x_tight| + column scale) + atol) of the tight run, except at the output times within the event
// band of an event (plus one interval): there a located time that differs within the band puts a jump of an
// algebraic unknown or a mode on either side of the output time, so those rows are not compared.
constexpr double kBand = 100.0;

void expect_within_band(const Trajectories& run, const Trajectories& tight, const Case& c, const Draw& d) {
  ASSERT_EQ(run.rows.size(), tight.rows.size());
  ASSERT_EQ(run.names, tight.names);
  const auto scale = column_scales(tight);
  const double t_band = event_band(c, d.rtol);
  int reported = 0;
  std::size_t compared = 0;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const double t = tight.rows[k][0];
    bool near_event = false;
    for (const auto& e : c.events) near_event = near_event || std::abs(e.t - t) <= t_band + d.interval;
    if (near_event) continue;
    ++compared;
    for (std::size_t i = 1; i < run.names.size(); ++i) {
      const double x = run.rows[k][i], ref = tight.rows[k][i];
      if (is_mode_column(run.names[i])) {
        EXPECT_EQ(x, ref) << run.names[i] << " at t = " << t;
        continue;
      }
      // atol = rtol * 1e-2 per unit of nominal (the draws' setting; nominal 1 for the small twist states).
      const double band = kBand * (d.rtol * (std::abs(ref) + scale[i]) + d.rtol * 1e-2) + 1e-9 * scale[i];
      if (!(std::abs(x - ref) <= band) && reported++ < 5)
        ADD_FAILURE() << run.names[i] << " at t = " << t << ": " << x << " vs tight " << ref << " (band " << band << ")";
    }
  }
  EXPECT_GE(compared, run.rows.size() / 2) << "rows compared";
}

void expect_hand_solution(const Trajectories& tight, const Case& c) {
  if (!c.exact) return;
  for (const auto& row : tight.rows)
    for (const auto& [name, value] : c.exact(row[0])) {
      const auto it = std::find(tight.names.begin(), tight.names.end(), name);
      ASSERT_NE(it, tight.names.end()) << name;
      EXPECT_NEAR(row[static_cast<std::size_t>(it - tight.names.begin())], value, 1e-6) << name << " at t = " << row[0];
    }
}

// The tight run: 100 x below the tightest draw. (First starts at this rtol only through the solver's error-test
// retry at t = 0: IDACalcIC leaves the algebraic sine output's start derivative at 0; docs/validation.md.)
constexpr double kTightRtol = 1e-10;

TEST(EventProperties, RandomGridsStopTimesAndTolerancesKeepTheReferenceModesAndStates) {
  const std::vector<Case> cases = all_cases();
  ASSERT_GE(cases.size(), 7u);  // 4 examples + 3 friction elements
  std::mt19937_64 rng(14);
  constexpr std::size_t kDraws = 210;
  int on_event = 0;
  for (std::size_t k = 0; k < kDraws; ++k) {
    const Draw d = draw(rng, cases, k);
    const Case& c = cases[d.case_index];
    on_event += d.on_event ? 1 : 0;
    SCOPED_TRACE(fmt::format("draw {}: {} interval {:.17g} s, stop {:.17g} s, rtol {:.3g}", k, c.name, d.interval, d.stop, d.rtol));
    const auto times = TransientSolver::grid(0.0, d.stop, d.interval);
    Trajectories run, tight;
    ASSERT_NO_THROW(run = c.run(times, d.rtol, d.rtol * 1e-2));
    ASSERT_NO_THROW(tight = c.run(times, kTightRtol, kTightRtol * 1e-2));
    expect_hand_solution(tight, c);
    expect_reference_sequence(run, c, d);
    expect_reference_sequence(tight, c, Draw{d.case_index, d.interval, d.stop, kTightRtol, d.on_event});
    expect_within_band(run, tight, c, d);
    if (HasFailure()) break;  // the trace names the draw; one is enough to reproduce
  }
  EXPECT_GE(on_event, 40) << "draws with output times on event times";
}

// The defect users hit (issue 14): `edrive example Friction` at its own Interval (1e-3 s) stopped with
// IDA_ILL_INPUT ("Root found at and very near t = 0.0593393") after the clutch's break-away.
TEST(EventProperties, FrictionRunsAtItsOwnInterval) {
  ExampleRunOptions o;
  ExampleTable t;
  ASSERT_NO_THROW(t = run_example("Friction", o));
  EXPECT_NEAR(t.rows.back()[0], 3.0, 1e-12);
}

// First at rtol 1e-10 / 1e-11 (atol 1e-2 rtol): the error test failed at t = 0 down to IDAS's minimum step on the
// algebraic sine output (IDACalcIC leaves its start derivative at 0); the solver retries that first interval with
// the algebraic unknowns out of the error test.
TEST(EventProperties, FirstStartsAtVeryTightTolerances) {
  for (double rtol : {1e-10, 1e-11}) {
    ExampleTable t;
    ASSERT_NO_THROW(t = run_example_at("First", TransientSolver::grid(0.0, 1.0, 0.0005), rtol, rtol * 1e-2)) << rtol;
    EXPECT_EQ(t.stats.algebraic_test_relaxations, 1) << rtol;
    EXPECT_NEAR(t.rows.back()[0], 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace edrive::models
