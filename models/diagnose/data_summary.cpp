#include "models/diagnose/data_summary.h"

#include <cmath>
#include <numbers>
#include <set>

namespace edrive::diagnose {

DataSummary summarise_data(const SelectionContext& ctx) {
  DataSummary d;
  d.n_points = static_cast<int>(ctx.n);
  d.n_cells = ctx.folds.n_cells;
  d.folds_used = ctx.fold_count();
  std::set<double> temps;
  std::set<int> modes;
  double floor = 0.0;
  for (const auto& ob : ctx.in.obs) {
    temps.insert(ob.oil_temp_C);
    modes.insert(ob.mode);
    floor += std::sqrt(2.0 / std::numbers::pi) * ob.sigma_W / ob.measured_W;
  }
  d.temperatures_C.assign(temps.begin(), temps.end());
  d.modes.assign(modes.begin(), modes.end());
  d.noise_floor_mape_pct = 100.0 * floor / static_cast<double>(ctx.n);
  return d;
}

}  // namespace edrive::diagnose
