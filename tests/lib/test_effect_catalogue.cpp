// Effects are declared once, by the component that carries them (lib/effect.h), and found by id: the builder
// and both diagnoses use ParameterSet::effect_sites and the model's own list, never a second list of names.
#include <set>

#include <gtest/gtest.h>

#include "components/rotary/fixed.h"
#include "components/rotary/torque_source.h"
#include "components/signal/constant.h"
#include "lib/effect.h"
#include "lib/error.h"
#include "lib/registry.h"
#include "models/diagnose/catalogue.h"
#include "solver/steady_state_solver.h"
#include "tests/test_support.h"

namespace edrive {

// A component written for this test only: a damper whose loss carries its own effect. Nothing outside this
// file names the effect, yet the model, the catalogue and the diagnosis's list find it.
EDRIVE_DECLARE_EFFECT({.id = "test_damping_scale",
                       .component = "damper (test)",
                       .mechanism = "damping level (scale)",
                       .source = "this test",
                       .beta_min = -0.5,
                       .beta_max = 1.0,
                       .expected_sign = 0,
                       .admissible = Range::at_least(-0.9),
                       .law = "damping level: d (1 + beta)"})

namespace {

class ScaledDamper final : public Element<ScaledDamper> {
 public:
  ScaledDamper(const ComponentContext& ctx, double d) : Element(ctx) {
    d_ = parameter("d", "N.m.s/rad", d, Range::non_negative(), "damping coefficient");
    scale_ = effect("test_damping_scale");
    flange_a = rotary_port("flange_a");
    flange_b = rotary_port("flange_b");
    heat_port = optional_heat_port("heat_port");
  }
  std::string type_name() const override { return "ScaledDamper"; }

  RotaryPort flange_a, flange_b;
  ThermalPort heat_port;

  template <class S>
  void residual(const LocalView<S>& v, LocalResidual<S>& r) const {
    const S w_rel = v(flange_b) - v(flange_a);
    const S tau = v(d_) * (1.0 + v(scale_)) * w_rel;
    r.flow(flange_b) += tau;
    r.flow(flange_a) -= tau;
    r.flow(heat_port) -= tau * w_rel;
  }

 private:
  ParamRef d_, scale_;
};

// T = 12 N m through d = 2 N m s/rad with beta = 0.5: d (1 + beta) = 3 N m s/rad, w = 12 / 3 = 4 rad/s.
TEST(EffectCatalogue, AnEffectDeclaredInItsComponentIsFoundByIdAlone) {
  Model m("s");
  auto& T = m.add<Constant>("T", 12.0, "N.m");
  auto& src = m.add<TorqueSource>("src");
  auto& d = m.add<ScaledDamper>("d", 2.0);
  auto& housing = m.add<Fixed>("housing");
  m.connect(T.y, src.tau);
  m.connect(src.flange, d.flange_a);
  m.connect(d.flange_b, housing.flange);
  m.assemble();

  const auto sites = m.parameters().effect_sites("test_damping_scale");
  ASSERT_EQ(sites.size(), 1u);
  EXPECT_EQ(m.parameters().info(sites[0]).name, "s.d.effect.test_damping_scale");
  EXPECT_EQ(m.parameters().value(sites[0]), 0.0);  // nominal
  const auto listed = diagnose::map_effects(m);
  ASSERT_EQ(listed.size(), 1u);
  EXPECT_EQ(listed[0].id, "test_damping_scale");
  EXPECT_EQ(diagnose::catalogue_entry("test_damping_scale").law, "damping level: d (1 + beta)");

  m.parameters().set(sites[0], 0.5);
  const auto y = SteadyStateSolver(m).solve(0.0).y;
  EXPECT_NEAR(m.value_of("s.src.flange.w", y.data()), 4.0, 1e-9);
  // The admissible range of the declaration is the parameter's range.
  test::expect_error<ModelError>([&] { m.parameters().set(sites[0], -0.95); }, {"s.d", "effect.test_damping_scale", "[-0.9, inf]"});
}

struct Undeclared final : public Element<Undeclared> {
  explicit Undeclared(const ComponentContext& ctx) : Element(ctx) { (void)effect("no_such_effect"); }
  std::string type_name() const override { return "Undeclared"; }
  template <class S>
  void residual(const LocalView<S>&, LocalResidual<S>&) const {}
};

TEST(EffectCatalogue, UndeclaredEffectIsAModelErrorNamingComponentAndId) {
  Model m("s");
  test::expect_error<ModelError>([&] { m.add<Undeclared>("u"); }, {"s.u", "no_such_effect", "not declared"});
}

TEST(EffectCatalogue, UnknownIdListsTheDeclaredOnes) {
  test::expect_error<InputError>([] { (void)EffectCatalogue::instance().at("windage_w4"); },
                                 {"windage_w4", "windage_w3", "mesh_mu_scale", "h_speed"});
}

// Every declaration is self-consistent: beta = 0 (the nominal model) admissible, the plausible range inside the
// admissible one, an expected sign that the plausible range allows, and the texts the reports print.
TEST(EffectCatalogue, EveryDeclarationIsConsistent) {
  std::set<std::string> ids;
  for (const auto& e : EffectCatalogue::instance().entries()) {
    SCOPED_TRACE(e.id);
    EXPECT_TRUE(ids.insert(e.id).second);
    EXPECT_TRUE(e.admissible.contains(0.0));
    EXPECT_LT(e.beta_min, e.beta_max);
    EXPECT_TRUE(e.admissible.contains(e.beta_min) && e.admissible.contains(e.beta_max));
    // The range also bounds the refit, so it may reach past zero; it must hold betas of the expected sign.
    if (e.expected_sign > 0) {
      EXPECT_GT(e.beta_max, 0.0);
    }
    if (e.expected_sign < 0) {
      EXPECT_LT(e.beta_min, 0.0);
    }
    EXPECT_FALSE(e.component.empty() || e.mechanism.empty() || e.source.empty() || e.law.empty());
  }
  // The library's catalogue (diagnosis.md): 16 loss-map effects and 3 thermal ones.
  for (const char* id : {"mesh_mu_scale", "mesh_mu_visc_law", "mesh_mu_speed_law", "mesh_rolling_film", "bearing_f0_scale",
                         "bearing_f0_visc_law", "bearing_f1_scale", "bearing_preload_temp", "seal_scale", "seal_temp",
                         "churn_immersion", "churn_visc_law", "windage_w3", "pump_loss", "const_drag_torque",
                         "sensor_offset_out", "h_speed", "radiation", "extra_mass"})
    EXPECT_EQ(ids.count(id), 1u) << id;
}

// No component spells an effect parameter by hand: every "effect.<declared id>" parameter of every registered
// component is marked with its declaration (so effect_sites finds it).
TEST(EffectCatalogue, EveryComponentDeclaresItsEffectsThroughTheCatalogue) {
  for (const auto& entry : ComponentRegistry::instance().entries()) {
    SCOPED_TRACE(entry.type_name);
    Model m("r");
    (void)entry.make(m);
    const auto& ps = m.parameters();
    for (int p = 0; p < static_cast<int>(ps.size()); ++p) {
      const std::string& n = ps.info(p).name;
      const auto at = n.find(".effect.");
      if (at == std::string::npos) continue;
      const std::string id = n.substr(at + 8);
      if (EffectCatalogue::instance().find(id) == nullptr) continue;  // an effect law's constant (nu_ref, c_w, ...)
      ASSERT_NE(ps.info(p).effect, nullptr) << n;
      EXPECT_EQ(ps.info(p).effect->id, id);
    }
  }
}

}  // namespace
}  // namespace edrive
