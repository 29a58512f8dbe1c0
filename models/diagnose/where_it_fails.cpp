#include "models/diagnose/where_it_fails.h"

#include <algorithm>
#include <cmath>

#include "models/diagnose/fit_quality.h"
#include "models/diagnose/spin_load_split.h"

namespace edrive::diagnose {

namespace {

double log_floored(double v) { return std::log(std::max(std::abs(v), 1e-9)); }

std::vector<RankCorrelation> rank_correlations(const std::vector<Observation>& obs, const std::vector<double>& z) {
  std::vector<double> ln_n, ln_T, temp, visc, ln_P, order;
  bool has_visc = true, has_order = true;
  for (const auto& ob : obs) {
    ln_n.push_back(log_floored(ob.output_speed_rpm));
    ln_T.push_back(log_floored(ob.output_torque_Nm));
    temp.push_back(ob.oil_temp_C);
    visc.push_back(ob.viscosity_mm2_s);
    has_visc = has_visc && ob.viscosity_mm2_s > 0.0 && std::isfinite(ob.viscosity_mm2_s);
    ln_P.push_back(log_floored(ob.output_power_W));
    order.push_back(ob.acquisition_order);
    has_order = has_order && ob.acquisition_order >= 0;
  }
  std::vector<RankCorrelation> c;
  c.push_back(spearman("ln n", ln_n, z));
  c.push_back(spearman("ln T", ln_T, z));
  c.push_back(spearman("oil temperature", temp, z));
  if (has_visc) c.push_back(spearman("viscosity", visc, z));
  c.push_back(spearman("ln P_out", ln_P, z));
  if (has_order) c.push_back(spearman("acquisition order", order, z));
  return c;
}

}  // namespace

WhereItFails where_it_fails(const SelectionContext& ctx) {
  WhereItFails w;
  w.before = fit_quality(ctx.y, ctx.model, ctx.sigma, 0);
  w.dP_pct = deviation_pct(ctx.y, ctx.model);
  w.z.assign(ctx.z.data(), ctx.z.data() + ctx.z.size());
  w.correlations = rank_correlations(ctx.in.obs, w.z);
  w.spin_load = spin_load_split(ctx.in.obs, ctx.sigma, ctx.z);
  w.region = find_region(ctx.region_x, w.z, w.dP_pct, ctx.region);
  return w;
}

}  // namespace edrive::diagnose
