#include "components/lubricant/lubricant.h"

#include <fmt/format.h>

#include "lib/error.h"

namespace edrive {

LubricantParams declare_lubricant(Component& c, const std::string& prefix, const LubricantSpec& spec) {
  if (!(spec.nu40_mm2_s > spec.nu100_mm2_s)) {
    throw ModelError(fmt::format("component '{}': lubricant '{}' needs nu40 > nu100 (got {} and {} mm2/s)", c.name(),
                                 spec.name, spec.nu40_mm2_s, spec.nu100_mm2_s));
  }
  LubricantParams p;
  p.grease = spec.grease;
  p.owner = &c;
  p.source = spec.name.empty() ? c.name() + "." + prefix : "lubricant " + spec.name;
  // ASTM D341 is valid for nu >= about 2 mm2/s: the lower bounds keep log10(log10(nu + c)) defined.
  p.nu40 = c.parameter(prefix + ".nu40", "mm2/s", spec.nu40_mm2_s, Range::at_least(2.0), "kinematic viscosity at 40 degC");
  p.nu100 = c.parameter(prefix + ".nu100", "mm2/s", spec.nu100_mm2_s, Range::at_least(1.5), "kinematic viscosity at 100 degC");
  p.rho15 = c.parameter(prefix + ".rho15", "kg/m3", spec.rho15_kg_m3, Range::closed(500.0, 2000.0), "density at 15 degC");
  p.a_rho = c.parameter(prefix + ".a_rho", "1/K", spec.a_rho_per_K, Range::closed(0.0, 2e-3), "density expansion coefficient");
  p.c = c.parameter(prefix + ".walther_c", "mm2/s", spec.walther_c, Range::closed(0.5, 1.0), "Ubbelohde-Walther constant");
  p.alpha_p = c.parameter(prefix + ".alpha_p", "1/Pa", spec.alpha_p_per_Pa, Range::non_negative(), "pressure-viscosity coefficient");
  return p;
}

namespace lubricant {

void check_range(const LubricantParams& p, double T_K, double nu_mm2_s) {
  if (p.owner == nullptr) return;
  WarningLog* log = p.owner->listening_warning_log();
  if (log == nullptr) return;  // a trial state of the solver
  if (T_K < kFitMinK || T_K > kFitMaxK)
    log->report(p.source, "oil temperature outside the range of the viscosity fit (the Ubbelohde-Walther / ASTM D341 "
                          "two-point fit through 40 and 100 degC is used from -10 to 150 degC, physics.md 2.1); "
                          "the viscosity is extrapolated",
                fmt::format("T = {:.1f} degC, nu = {:.4g} mm2/s", T_K - 273.15, nu_mm2_s));
  if (nu_mm2_s < kMinViscosity_mm2_s)
    log->report(p.source, "kinematic viscosity below 2 mm2/s, where the simplified ASTM D341 form does not hold "
                          "(physics.md 2.1)",
                fmt::format("nu = {:.4g} mm2/s at T = {:.1f} degC", nu_mm2_s, T_K - 273.15));
}

}  // namespace lubricant

}  // namespace edrive
