// For every registered component: the AD Jacobian dF/dy + cj dF/dy' equals central finite differences of
// the residual at random states, and the sparsity pattern contains every non-zero. New components are
// covered automatically through the registry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <random>
#include <vector>

#include "components/signal/constant.h"
#include "lib/model.h"
#include "lib/registry.h"

namespace edrive {
namespace {

struct Probe {
  explicit Probe(const RegistryEntry& e) : m("probe") {
    Component& c = e.make(m);
    // Feed every signal input from a constant so the component can be assembled on its own.
    for (const auto& p : c.ports()) {
      if (p.kind != PortKind::SignalInput) continue;
      auto& k = m.add<Constant>("feed_" + p.name, 1.7, p.unit);
      SignalInput in;
      in.owner = &c;
      in.index = static_cast<int>(&p - c.ports().data());
      in.slot = p.slot;
      m.connect(k.y, in);
    }
    m.assemble_unchecked();
  }
  Model m;
};

}  // namespace
// Readable test parameter names in gtest output.
void PrintTo(const RegistryEntry& e, std::ostream* os) { *os << e.type_name; }
namespace {

// Upper bound on the parameters one component skips at a range edge. Seen (2026-12-22): 11 parameters in 9
// components, at most 2 in one (BearingSchaeffler: effect.F_ref, oil.alpha_p; SpinLossEffects: effect.c_w,
// oil.alpha_p). Most are small positive values (alpha_p ~ 2e-8 1/Pa) for which the step h = 1e-6 crosses 0.
constexpr std::size_t kMaxSkippedParameters = 2;

class ComponentJacobian : public ::testing::TestWithParam<RegistryEntry> {};

TEST_P(ComponentJacobian, MatchesCentralDifferencesAndPatternHoldsEveryNonZero) {
  Probe probe(GetParam());
  Model& m = probe.m;
  const int n = m.size();
  const SparsePattern& pat = m.jacobian_pattern();
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.2, 1.5);
  Workspace ws = m.make_workspace();
  for (int trial = 0; trial < 3; ++trial) {
    std::vector<double> y(static_cast<std::size_t>(n)), yp(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      const auto& uk = m.unknowns()[static_cast<std::size_t>(i)];
      const double sign = (trial == 1 && i % 2 == 1) ? -1.0 : 1.0;  // also probe reversed flows
      y[static_cast<std::size_t>(i)] = uk.start + sign * uk.nominal * u(rng);
      yp[static_cast<std::size_t>(i)] = sign * uk.nominal * u(rng);
    }
    const double t = 0.3 + 0.4 * trial;
    const double cj = 0.5 + 10.0 * trial;
    std::vector<double> J(static_cast<std::size_t>(pat.nnz()));
    m.jacobian(ws, t, y.data(), yp.data(), cj, J.data());
    std::vector<double> Fp(static_cast<std::size_t>(n)), Fm(static_cast<std::size_t>(n));
    for (int col = 0; col < n; ++col) {
      const double h = 1e-6 * std::max(1.0, std::abs(y[static_cast<std::size_t>(col)]));
      auto yy = y, yyp = yp;
      yy[static_cast<std::size_t>(col)] += h;
      yyp[static_cast<std::size_t>(col)] += cj * h;
      m.residual(ws, t, yy.data(), yyp.data(), Fp.data());
      yy[static_cast<std::size_t>(col)] -= 2.0 * h;
      yyp[static_cast<std::size_t>(col)] -= 2.0 * cj * h;
      m.residual(ws, t, yy.data(), yyp.data(), Fm.data());
      for (int row = 0; row < n; ++row) {
        const double fd = (Fp[static_cast<std::size_t>(row)] - Fm[static_cast<std::size_t>(row)]) / (2.0 * h);
        const auto k = pat.find(row, col);
        const double ad = k >= 0 ? J[static_cast<std::size_t>(k)] : 0.0;
        if (k < 0) {
          EXPECT_LT(std::abs(fd), 1e-9) << GetParam().type_name << ": non-zero dF(" << m.equations()[static_cast<std::size_t>(row)].name
                                        << ")/d(" << m.unknowns()[static_cast<std::size_t>(col)].name << ") outside the pattern";
        }
        EXPECT_NEAR(ad, fd, 1e-6 * std::max(1.0, std::abs(fd)))
            << GetParam().type_name << ": dF(" << m.equations()[static_cast<std::size_t>(row)].name << ")/d("
            << m.unknowns()[static_cast<std::size_t>(col)].name << ")";
      }
    }
  }
}

// The pattern holds only the structural non-zeros the assembly probed (lib/model.cpp build_patterns): in every
// value of every mode (one mode switched at a time), at states on both sides of the start values, no non-zero
// derivative may fall outside it (KLU would never see it).
TEST_P(ComponentJacobian, PatternHoldsEveryNonZeroInEveryMode) {
  Probe probe(GetParam());
  Model& m = probe.m;
  const int n = m.size();
  const SparsePattern& pat = m.jacobian_pattern();
  std::vector<std::pair<int, int>> mode_values;  // (global mode index, value)
  for (const auto& c : m.components())
    for (std::size_t k = 0; k < c->modes().size(); ++k)
      for (int v = c->modes()[k].min; v <= c->modes()[k].max; ++v)
        mode_values.emplace_back(c->layout().mode_base + static_cast<int>(k), v);
  if (mode_values.empty()) mode_values.emplace_back(-1, 0);
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  std::bernoulli_distribution flip(0.5);
  int outside = 0;
  for (const auto& [mode, value] : mode_values) {
    Workspace ws = m.make_workspace();  // the initial modes, one switched
    if (mode >= 0) ws.modes()[static_cast<std::size_t>(mode)] = value;
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<double> y(static_cast<std::size_t>(n)), yp(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const auto& uk = m.unknowns()[static_cast<std::size_t>(i)];
        y[static_cast<std::size_t>(i)] = uk.start + (flip(rng) ? -1.0 : 1.0) * uk.nominal * u(rng);
        yp[static_cast<std::size_t>(i)] = (flip(rng) ? -1.0 : 1.0) * uk.nominal * u(rng);
      }
      std::vector<double> Fp(static_cast<std::size_t>(n)), Fm(static_cast<std::size_t>(n));
      for (int col = 0; col < n; ++col) {
        const double h = 1e-6 * std::max(1.0, std::abs(y[static_cast<std::size_t>(col)]));
        auto yy = y, yyp = yp;
        yy[static_cast<std::size_t>(col)] += h;
        yyp[static_cast<std::size_t>(col)] += h;
        m.residual(ws, 0.5, yy.data(), yyp.data(), Fp.data());
        yy[static_cast<std::size_t>(col)] -= 2.0 * h;
        yyp[static_cast<std::size_t>(col)] -= 2.0 * h;
        m.residual(ws, 0.5, yy.data(), yyp.data(), Fm.data());
        for (int row = 0; row < n; ++row) {
          const double fd = (Fp[static_cast<std::size_t>(row)] - Fm[static_cast<std::size_t>(row)]) / (2.0 * h);
          if (pat.find(row, col) >= 0 || !std::isfinite(fd) || std::abs(fd) < 1e-9) continue;
          ++outside;
          ADD_FAILURE() << GetParam().type_name << " (mode " << mode << " = " << value << "): non-zero dF("
                        << m.equations()[static_cast<std::size_t>(row)].name << ")/d("
                        << m.unknowns()[static_cast<std::size_t>(col)].name << ") = " << fd << " outside the pattern";
        }
      }
    }
  }
  EXPECT_EQ(outside, 0);
}

TEST_P(ComponentJacobian, ParameterDerivativesMatchCentralDifferences) {
  Probe probe(GetParam());
  Model& m = probe.m;
  const int n = m.size();
  std::vector<double> y = m.start_values(), yp(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    y[static_cast<std::size_t>(i)] += 0.7 * m.unknowns()[static_cast<std::size_t>(i)].nominal;
    yp[static_cast<std::size_t>(i)] = 0.3 * m.unknowns()[static_cast<std::size_t>(i)].nominal;
  }
  std::vector<double> dp(static_cast<std::size_t>(n)), Fp(static_cast<std::size_t>(n)), Fm(static_cast<std::size_t>(n));
  // A parameter whose value lies within h of its range's edge cannot take a central difference: it is skipped, but
  // counted and named, so that a change of defaults or ranges cannot quietly leave a component's parameters untested.
  std::vector<std::string> skipped;
  Workspace ws = m.make_workspace();
  for (int p = 0; p < static_cast<int>(m.parameters().size()); ++p) {
    m.residual_param_derivative(ws, 0.4, y.data(), yp.data(), p, dp.data());
    const double v = m.parameters().value(p);
    const double h = 1e-6 * std::max(1.0, std::abs(v));
    const auto& range = m.parameters().info(p).range;
    if (!range.contains(v - h) || !range.contains(v + h)) {
      skipped.push_back(m.parameters().info(p).name);
      continue;
    }
    m.parameters().set(p, v + h);
    m.residual(ws, 0.4, y.data(), yp.data(), Fp.data());
    m.parameters().set(p, v - h);
    m.residual(ws, 0.4, y.data(), yp.data(), Fm.data());
    m.parameters().set(p, v);
    for (int row = 0; row < n; ++row) {
      const double fd = (Fp[static_cast<std::size_t>(row)] - Fm[static_cast<std::size_t>(row)]) / (2.0 * h);
      EXPECT_NEAR(dp[static_cast<std::size_t>(row)], fd, 1e-6 * std::max(1.0, std::abs(fd)))
          << GetParam().type_name << ": dF(" << m.equations()[static_cast<std::size_t>(row)].name << ")/d("
          << m.parameters().info(p).name << ")";
    }
  }
  if (!skipped.empty()) {
    std::string list;
    for (const auto& name : skipped) list += " " + name;
    std::printf("[ parameters at a range edge ] %s: %zu of %zu skipped:%s\n", GetParam().type_name.c_str(), skipped.size(),
                m.parameters().size(), list.c_str());
  }
  EXPECT_LE(skipped.size(), kMaxSkippedParameters) << GetParam().type_name;
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, ComponentJacobian, ::testing::ValuesIn(ComponentRegistry::instance().entries()),
                         [](const ::testing::TestParamInfo<RegistryEntry>& p) { return p.param.type_name; });

TEST(ComponentRegistry, CoversTheCoreLibrary) {
  // The registry is filled by static registration in each component's .cpp: 57 EDRIVE_REGISTER_COMPONENT uses in
  // components/ and models/ plus 2 direct ComponentRegistry::add calls (ConvectionSignal, ThermalCapacityLinearCp)
  // = 59 (2026-12-22). Exact, so that a component whose registration the linker drops (or a new one) is noticed:
  // a new component updates this count.
  EXPECT_EQ(ComponentRegistry::instance().entries().size(), 59u);
}

}  // namespace
}  // namespace edrive
