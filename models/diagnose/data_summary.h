// The data and noise section of the report (diagnosis.md "The report"): points, operating cells, folds,
// oil temperatures, modes, and the noise-floor MAPE mean(sqrt(2/pi) sigma_i / P_meas,i) 100 %, the MAPE a
// perfect model would still show (E|N(0, s)| = s sqrt(2/pi)).
#pragma once

#include <vector>

#include "models/diagnose/selection_context.h"

namespace edrive::diagnose {

struct DataSummary {
  int n_points = 0, n_cells = 0, folds_used = 0;
  std::vector<double> temperatures_C;  // distinct, ascending
  std::vector<int> modes;              // distinct, ascending
  double noise_floor_mape_pct = 0.0;
};

DataSummary summarise_data(const SelectionContext& ctx);

}  // namespace edrive::diagnose
