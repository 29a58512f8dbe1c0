// Pictures of a cycle run (gnuplot, PNG + SVG, data and scripts written next to them): the speed trace with the
// loss traces, the temperature trace, the loss-share bars and the energy-loss classification as heat maps
// (drive and coast; the total and each loss class). Without gnuplot the data and scripts are still written and ok = false with a message.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "models/analysis/plots.h"
#include "models/vehicle/dwell_classification.h"

namespace edrive::vehicle {

struct CyclePlotData {
  std::string title;  // e.g. "WLTC class 3b, physical gearbox"
  std::vector<double> time_s, v_ref_kmh, v_kmh;
  std::map<std::string, std::vector<double>> class_loss_W;  // per loss class, plus "total"
  std::vector<std::pair<std::string, std::vector<double>>> temperatures_C;  // steel, oil, housing
  std::map<std::string, double> class_share;  // fractions
  const DwellClassification* dwell = nullptr;
};

analysis::PlotResult plot_cycle(const CyclePlotData& d, const std::string& dir);

}  // namespace edrive::vehicle
